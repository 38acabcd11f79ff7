// Shifting velocity of the quasi-Lagrangian models (docs/theory.md "Shifting at a wall").
#include "operators/shiftingVelocity.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

namespace {

// x^n for a whole n, by repeated squaring. The anti-clustering exponent is 4 in every published
// setting, and std::pow was a tenth of a deltaStarSPH step (docs/results/performance.md).
double wholePower(double x, unsigned n)
{
    double result = 1.0;
    for (; n != 0; n >>= 1, x *= x)
        if (n & 1u) result *= x;
    return result;
}

} // namespace

template <int D>
void computeShiftingVelocity(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                             const WendlandC2<D>& kernel, double dx, double uMax, const ShiftingSettings& s,
                             const std::uint8_t* surface, const std::uint8_t* band, const Vec<D>* normal,
                             std::vector<Vec<D>>& shifting)
{
    shifting.assign(f.size, Vec<D>::Zero());
    if (!(uMax > 0.0)) return;   // Ma = 0: nothing moves, nothing to regularise
    const double scale = s.lengthOverH * kernel.h() * uMax;   // l Ma c0
    const double bound = 0.5 * uMax;
    const double inverseWdx = 1.0 / kernel.value(dx);
    const auto n = static_cast<std::ptrdiff_t>(f.size);
    const double support2 = kernel.supportSquared();
    const bool wholeExponent = s.n >= 0.0 && s.n <= 64.0 && s.n == std::floor(s.n);
    const auto exponent = wholeExponent ? static_cast<unsigned>(s.n) : 0u;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        const auto i = static_cast<std::size_t>(k);
        if (f.kind[i] != Kind::fluid || (surface && surface[i])) continue;
        Vec<D> sum = Vec<D>::Zero();
        double wallGamma = 0.0;   // sum over wall j of W_ij V_j: 1/2 on a flat wall face, 0 beyond 2h
        cells.forEachNeighbour(i, positions, [&](std::size_t j, const Vec<D>& rij, double r2) {
            if (r2 >= support2 || j == i) return;
            const double r = std::sqrt(r2);
            const double w = kernel.value(r);
            const double q = w * inverseWdx;
            const double weight = 1.0 + s.R * (wholeExponent ? wholePower(q, exponent) : std::pow(q, s.n));
            sum += (weight * f.volume[j] * kernel.gradientFactor(r)) * rij;
            if (f.kind[j] != Kind::fluid) wallGamma += w * f.volume[j];
        });
        // ALE wall condition: the transport velocity u + du of a particle at a fixed wall must not
        // cross it, and nothing in the pressure resists du; the shift fades out linearly in the wall's
        // share of the kernel, to 0 at a face (docs/theory.md, "Shifting at a wall").
        Vec<D> du = -(scale * std::max(0.0, 1.0 - 2.0 * wallGamma)) * sum;
        if (band && band[i]) du -= du.dot(normal[i]) * normal[i];
        const double magnitude = du.norm();
        if (magnitude > bound) du *= bound / magnitude;
        shifting[i] = du;
    }
}

template void computeShiftingVelocity<2>(const StageFields<2>&, const std::vector<Vec<2>>&, const CellList<2>&,
                                         const WendlandC2<2>&, double, double, const ShiftingSettings&,
                                         const std::uint8_t*, const std::uint8_t*, const Vec<2>*,
                                         std::vector<Vec<2>>&);
template void computeShiftingVelocity<3>(const StageFields<3>&, const std::vector<Vec<3>>&, const CellList<3>&,
                                         const WendlandC2<3>&, double, double, const ShiftingSettings&,
                                         const std::uint8_t*, const std::uint8_t*, const Vec<3>*,
                                         std::vector<Vec<3>>&);

} // namespace sph
