// The case description of a set-up (caseDescriptionOfSetup.hpp).
#include "setup/caseDescriptionOfSetup.hpp"

#include "setup/initialState.hpp"

#include <algorithm>
#include <limits>

namespace sph {

namespace {

template <int D> void referenceLengths(const SetupSettings<D>& s, const Vec<D>& g, CaseDescription& c)
{
    int up = D - 1;   // the axis along -g
    if (g.norm() > 0.0) g.cwiseAbs().maxCoeff(&up);
    const int length = up == 0 ? 1 : 0;
    c.tankLength = s.domainMax[length] - s.domainMin[length];
    c.tankWidth = 1.0;
    if constexpr (D == 3) {
        const int width = 3 - up - length;
        c.tankWidth = s.domainMax[width] - s.domainMin[width];
    }
    const bool upwards = g.norm() > 0.0 ? g[up] < 0.0 : true;
    double top = -std::numeric_limits<double>::infinity();
    for (const RegionSpec<D>& region : s.regions) {
        if (region.shape != RegionSpec<D>::Shape::box) return;   // H unknown
        top = std::max(top, upwards ? region.max[up] : -region.min[up]);
    }
    if (s.regions.empty()) return;
    c.fluidHeight = upwards ? top - s.domainMin[up] : s.domainMax[up] + top;
}

} // namespace

template <int D> CaseDescription describeCase(const SetupSettings<D>& s, double hdx, const Vec<D>& g)
{
    CaseDescription c;
    c.dimension = D;
    c.dx = s.dx;
    c.hdx = hdx;
    for (int a = 0; a < D; ++a) {
        const auto k = static_cast<std::size_t>(a);
        c.domainMin[k] = s.domainMin[a];
        c.domainMax[k] = s.domainMax[a];
        c.periodic[k] = s.periodic[k];
        // buildInitialState puts wall layers behind both faces of every non-periodic axis.
        c.wallFaces[2 * k] = c.wallFaces[2 * k + 1] = s.walls && !s.periodic[k];
    }
    c.wallLayers = wallLayers<D>(s, hdx);
    referenceLengths<D>(s, g, c);
    return c;
}

template CaseDescription describeCase<2>(const SetupSettings<2>&, double, const Vec<2>&);
template CaseDescription describeCase<3>(const SetupSettings<3>&, double, const Vec<3>&);

} // namespace sph
