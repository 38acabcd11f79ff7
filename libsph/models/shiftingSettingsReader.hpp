// Reading the `shifting { R 0.2; n 4; lengthOverH 2; }` entry of system/sphSchemes for the
// models with particle shifting (deltaStarSPH, rhodSPH); all keys optional.
#pragma once
#include "dictionary/dictionary.hpp"
#include "stage/shiftingSettings.hpp"

namespace sph {

[[nodiscard]] ShiftingSettings readShiftingSettings(const Dictionary& schemes);

} // namespace sph
