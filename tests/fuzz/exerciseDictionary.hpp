// The lookups the fuzz targets run on a parsed dictionary. Internal to tests/fuzz.
#pragma once
#include "dictionary/dictionary.hpp"

namespace sphFuzz {

// Every typed lookup on every entry (each either succeeds or throws sph::Error), the known-key
// check and getChoice, recursively into sub-dictionaries; then, on a copy, each plain value is
// set again from its rendering and must read back as the same tokens (else FuzzFinding).
void exerciseDictionary(const sph::Dictionary& dict);

} // namespace sphFuzz
