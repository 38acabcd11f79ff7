// A file of terms/ that includes io/: on terms/'s include roots it must not compile
// (tests/layers/CMakeLists.txt).
#include "io/particleFile.hpp"
