// libFuzzer target: arbitrary bytes as -set KEY=VALUE items, one a line (see fuzzInputs.hpp).
#include "fuzzInputs.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    sphFuzz::overridesInput({reinterpret_cast<const char*>(data), size});
    return 0;
}
