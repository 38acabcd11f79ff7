// Stage powers of the energy balance (functionObjects/energyPowers.hpp).
#include "functionObjects/energyPowers.hpp"

#include "core/particleSet.hpp"
#include "kernel/wendlandC2.hpp"
#include "neighbour/cellList.hpp"
#include "operators/vorticity.hpp"
#include "solver/rankDistribution.hpp"

#include <algorithm>
#include <cstddef>

namespace sph {

double StagePowers::numerical(const std::vector<EnergyPart>& list) const
{
    double sum = wall + shift;
    for (std::size_t k = 0; k < list.size() && k < parts.size(); ++k)
        if (list[k].role == EnergyRole::numerical) sum += parts[k];
    return sum;
}

template <int D>
double partPower(const StageFields<D>& f, const std::vector<double>& mass, const Rates<D>& rates, const std::uint8_t* own)
{
    double sum = 0.0;   // serial: reproducible
    for (std::size_t i = 0; i < f.size; ++i) {
        if (f.kind[i] != Kind::fluid || (own && !own[i])) continue;
        const double rho = f.density[i];
        sum += mass[i] * (f.velocity[i].dot(rates.dudt[i]) + f.pressure[i] / (rho * rho) * rates.drhodt[i]);
    }
    return sum;
}

namespace {

// flags[i] = 1 for the fluid particles with a wall particle closer than the kernel support, from
// the wall side (walls are the fewer); serial, as the sums.
template <int D>
void markFluidNearWalls(const ParticleSet<D>& set, const CellList<D>& cells, const WendlandC2<D>& kernel,
                        std::vector<unsigned char>& flags)
{
    flags.assign(set.size(), 0);
    const double support2 = kernel.supportSquared();
    for (std::size_t w = 0; w < set.size(); ++w) {
        if (set.kind[w] == Kind::fluid) continue;
        cells.forEachNeighbour(w, set.position, [&](std::size_t j, const Vec<D>&, double r2) {
            if (r2 < support2 && set.kind[j] == Kind::fluid) flags[j] = 1;
        });
    }
}

} // namespace

template <int D> StagePowers EnergyPowers<D>::compute(const StageState<D>& s)
{
    const StageFields<D>& f = *s.fields;
    const ParticleSet<D>& set = *s.particles;
    const FluidProperties<D>& fluid = *s.fluid;
    if (parts_.empty()) parts_ = s.model->energyParts();
    if (!s.partRates) s.model->partRates(f, set.position, *s.cells, *s.kernel, rates_);
    const std::vector<Rates<D>>& rates = s.partRates ? *s.partRates : rates_;

    const std::uint8_t* own = s.ranks ? s.ranks->own().data() : nullptr;
    StagePowers p;
    p.parts.resize(parts_.size());
    for (std::size_t k = 0; k < parts_.size(); ++k) p.parts[k] = partPower<D>(f, set.mass, rates[k], own);
    const Mat<D>* G = nullptr;
    if (fluid.nu > 0.0 || f.eddyViscosity) {
        G = stageVelocityGradient<D>(f, set.position, *s.cells, *s.kernel, L_, gradient_);
        markFluidNearWalls<D>(set, *s.cells, *s.kernel, nearWall_);
    }
    for (std::size_t i = 0; i < f.size; ++i) {
        if (f.kind[i] != Kind::fluid || (own && !own[i])) continue;
        const double m = set.mass[i];
        p.nonInertial -= m * s.frameAcceleration.dot(f.velocity[i]);
        if (f.shiftingVelocity) p.shift -= m * fluid.g.dot(f.shiftingVelocity[i]);
        if (G) {
            const double nuT = f.eddyViscosity ? f.eddyViscosity[i] : 0.0;
            const double perNu = fluid.rho0 * curlSquared<D>(G[i]) * f.volume[i];
            const double power = (fluid.nu + nuT) * perNu;
            p.enstrophy -= power;
            p.enstrophyEddy -= nuT * perNu;
            if (nearWall_[i]) p.enstrophyWall -= power;
        }
    }
    if (s.ranks) {
        // Every rank's sums, added in rank order.
        std::vector<double> v{p.nonInertial, p.shift, p.enstrophy, p.enstrophyEddy, p.enstrophyWall};
        v.insert(v.end(), p.parts.begin(), p.parts.end());
        v = s.ranks->comm().sum(v);
        p.nonInertial = v[0];
        p.shift = v[1];
        p.enstrophy = v[2];
        p.enstrophyEddy = v[3];
        p.enstrophyWall = v[4];
        std::copy(v.begin() + 5, v.end(), p.parts.begin());
    }
    for (std::size_t k = 0; k < parts_.size(); ++k) {
        if (parts_[k].role == EnergyRole::viscous) p.viscous += p.parts[k];
        if (parts_[k].role == EnergyRole::exchange) p.wall += p.parts[k];
    }
    return p;
}

template double partPower<2>(const StageFields<2>&, const std::vector<double>&, const Rates<2>&, const std::uint8_t*);
template double partPower<3>(const StageFields<3>&, const std::vector<double>&, const Rates<3>&, const std::uint8_t*);
template class EnergyPowers<2>;
template class EnergyPowers<3>;

} // namespace sph
