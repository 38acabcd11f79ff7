// What the fuzz targets do with one input, shared with the Catch2 test that replays the saved
// regression inputs (tests/dictionary/fuzzRegressionTests.cpp), so both run the same code.
// A malformed input must end in sph::Error, which these functions catch; anything else that
// escapes (another exception type, FuzzFinding from a broken invariant) or any crash is a bug.
#pragma once
#include <stdexcept>
#include <string_view>

namespace sphFuzz {

// A broken invariant of the dictionary found while exercising an input (not an input error).
class FuzzFinding : public std::logic_error {
  public:
    using std::logic_error::logic_error;
};

// Parses the bytes as a dictionary file, then looks up every entry as every supported type,
// descends into the sub-dictionaries and re-sets each value from its rendering.
void dictionaryInput(std::string_view bytes);

// Each line of the bytes is one `-set KEY=VALUE` item, routed to copies of the controlDict
// and sphSchemes of tutorials/damBreak2D, then both are exercised as above.
void overridesInput(std::string_view bytes);

} // namespace sphFuzz
