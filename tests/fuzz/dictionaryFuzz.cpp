// libFuzzer target: arbitrary bytes as the text of a dictionary file (see fuzzInputs.hpp).
#include "fuzzInputs.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    sphFuzz::dictionaryInput({reinterpret_cast<const char*>(data), size});
    return 0;
}
