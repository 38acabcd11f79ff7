// The largest decay rate of an SPH diffusion on a lattice (time/diffusionStability.hpp).
#include "time/diffusionStability.hpp"

#include "core/lattice.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace sph {

namespace {

template <int D> struct LatticeSum {
    std::vector<Vec<D>> offsets;   // lattice vectors r_j != 0 within the support
    std::vector<double> weights;   // |grad W(r_j)| dx^D

    [[nodiscard]] double at(const Vec<D>& k) const
    {
        double s = 0.0;
        for (std::size_t j = 0; j < offsets.size(); ++j) s += weights[j] * (1.0 - std::cos(k.dot(offsets[j])));
        return s;
    }
};

// One lattice axis with the coordinates i * step for i = first, ..., last.
AxisLattice evenAxis(int first, int last, double step)
{
    AxisLattice axis;
    for (int i = first; i <= last; ++i) axis.coordinates.push_back(i * step);
    return axis;
}

template <int D> LatticeSum<D> latticeSum(const WendlandC2<D>& kernel, double dx)
{
    LatticeSum<D> sum;
    const int reach = static_cast<int>(std::ceil(kernel.support() / dx));
    std::array<AxisLattice, D> axes;
    axes.fill(evenAxis(-reach, reach, dx));
    forEachLatticeNode<D>(axes, [&](const Vec<D>& r, bool) {
        const double distance = r.norm();
        if (distance > 0.0 && distance < kernel.support()) {
            sum.offsets.push_back(r);
            sum.weights.push_back(std::abs(kernel.derivative(distance)) * std::pow(dx, D));
        }
    });
    return sum;
}

} // namespace

template <int D> double latticeDiffusionNumber(const WendlandC2<D>& kernel, double dx)
{
    const LatticeSum<D> sum = latticeSum(kernel, dx);
    // S is even and 2 pi / dx periodic in each component: scan [0, pi/dx]^D on a grid, then refine
    // the best point by a compass search (the maximum lies inside the box, not at a corner).
    const int points = D == 2 ? 65 : 25;
    const double spacing = std::numbers::pi / dx / (points - 1);
    Vec<D> best = Vec<D>::Zero();
    double bestValue = 0.0;
    std::array<AxisLattice, D> axes;
    axes.fill(evenAxis(0, points - 1, spacing));
    forEachLatticeNode<D>(axes, [&](const Vec<D>& k, bool) {
        if (const double s = sum.at(k); s > bestValue) {
            bestValue = s;
            best = k;
        }
    });
    for (double step = spacing; step > 1e-9 * spacing;) {
        bool moved = false;
        for (int a = 0; a < D && !moved; ++a)
            for (const double sign : {1.0, -1.0}) {
                Vec<D> k = best;
                k[a] += sign * step;
                if (const double s = sum.at(k); s > bestValue) {
                    bestValue = s;
                    best = k;
                    moved = true;
                    break;
                }
            }
        if (!moved) step *= 0.5;
    }
    return kernel.h() * bestValue;
}

template double latticeDiffusionNumber<2>(const WendlandC2<2>&, double);
template double latticeDiffusionNumber<3>(const WendlandC2<3>&, double);

} // namespace sph
