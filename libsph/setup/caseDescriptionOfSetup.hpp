// The case description caseSetup writes into 0/ (core/caseDescription.hpp), from
// system/caseSetupDict, the h/dx the walls are built for and gravity.
#pragma once
#include "core/caseDescription.hpp"
#include "setup/setupSettings.hpp"

namespace sph {

// The reference lengths of dE: L the domain's extent along the first horizontal axis (the
// first axis not along g), W 1 m in 2D and the extent along the remaining axis in 3D, H the
// highest top of the box regions above the floor (along -g; NaN when a region is not a box).
template <int D>
[[nodiscard]] CaseDescription describeCase(const SetupSettings<D>& setup, double hdx, const Vec<D>& g);

} // namespace sph
