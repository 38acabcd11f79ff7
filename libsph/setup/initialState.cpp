// Initial state of a case (issue: caseSetup): lattice fill, walls, initial fields.
#include "setup/initialState.hpp"

#include "core/error.hpp"
#include "core/lattice.hpp"
#include "setup/initialFields.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <iomanip>
#include <ostream>
#include <random>
#include <sstream>

#include <sys/resource.h>

namespace sph {

int autoWallLayers(double hdx) { return static_cast<int>(std::ceil(2.0 * hdx - 1e-9)); }

namespace {

template <int D> struct RegionFields {
    std::vector<CompiledExpression> velocity;
    CompiledExpression pressure;
    double top = 0.0;
};

template <int D>
RegionFields<D> compileRegion(const RegionSpec<D>& r, const std::string& file, const FluidProperties<D>& fluid)
{
    const ExpressionConstants constants{fluid.rho0, fluid.c0, fluid.g.norm()};
    std::vector<CompiledExpression> velocity;
    constexpr const char* axes = "xyz";
    for (int a = 0; a < D; ++a)
        velocity.emplace_back(r.velocity[a], file, "region '" + r.name + "' velocity " + axes[a], constants);
    RegionFields<D> f{std::move(velocity), CompiledExpression(r.pressure, file, "region '" + r.name + "' pressure", constants), 0.0};
    if (r.hydrostatic) {
        if (fluid.g.norm() == 0.0)
            throw Error(located(file, r.line, "region '" + r.name + "': pressure hydrostatic needs a non-zero g in constant/physicalProperties"));
        f.top = r.top(Vec<D>(-fluid.g.normalized()));
    }
    return f;
}

// Lattice nodes along one axis between lo and hi (as axisLattice counts them), as a double.
double nodesAlong(double lo, double hi, double dx)
{
    return std::max(0.0, std::floor((hi - lo) / dx * (1.0 + 1e-12) + 1e-9));
}

std::string humanBytes(double bytes)
{
    std::ostringstream s;
    s << std::setprecision(3) << bytes / (1024.0 * 1024.0 * 1024.0) << " GiB";
    return s.str();
}

} // namespace

double solverBytesPerParticle(int dimension)
{
    // about 8 bytes x (2 + 4) x (2D + 1) + 64
    return 8.0 * 6.0 * (2.0 * dimension + 1.0) + 64.0;
}

double runBytesPerParticle(int dimension, double hdx)
{
    // Fitted below the measured maximum resident set (a dam break at h/dx 1.41 and 2 in 2D, 1.5
    // and 2 in 3D): the estimate stays under what a run takes, so it refuses only the impossible.
    const double bytesPerNeighbour = dimension == 2 ? 9.0 : 0.5;
    constexpr double pi = 3.14159265358979323846;
    const double reach = 2.0 * hdx;   // the support radius 2h in dx
    const double neighbours = dimension == 2 ? pi * reach * reach : 4.0 / 3.0 * pi * reach * reach * reach;
    return solverBytesPerParticle(dimension) + bytesPerNeighbour * neighbours;
}

template <int D> SetupEstimate estimateSetup(const SetupSettings<D>& setup, double hdx)
{
    const int layers = wallLayers<D>(setup, hdx);
    double all = 1.0, interior = 1.0;
    for (int a = 0; a < D; ++a) {
        const double n = nodesAlong(setup.domainMin[a], setup.domainMax[a], setup.dx);
        interior *= n;
        all *= n + (setup.periodic[a] ? 0.0 : 2.0 * layers);
    }
    double fluid = 0.0;
    for (const RegionSpec<D>& r : setup.regions) {
        const bool box = r.shape == RegionSpec<D>::Shape::box;
        double nodes = 1.0;
        for (int a = 0; a < D; ++a) {
            const double lo = std::max(setup.domainMin[a], box ? r.min[a] : r.centre[a] - r.radius);
            const double hi = std::min(setup.domainMax[a], box ? r.max[a] : r.centre[a] + r.radius);
            nodes *= nodesAlong(lo, hi, setup.dx) + 1.0;
        }
        fluid += nodes;
    }
    SetupEstimate e;
    e.fluidParticles = std::min(fluid, interior);
    e.wallParticles = all - interior;
    e.bytes = solverBytesPerParticle(D) * (e.fluidParticles + e.wallParticles);
    return e;
}

void refuseOversizedSetup(const SetupEstimate& e, const std::string& file, double maxParticles, double availableBytes)
{
    const double particles = e.fluidParticles + e.wallParticles;
    std::ostringstream what;
    what << std::setprecision(3) << "about " << particles << " particles (" << e.fluidParticles << " fluid, "
         << e.wallParticles << " wall)";
    if (maxParticles > 0.0 && !(particles <= maxParticles)) {
        what << ", more than -maxParticles " << std::setprecision(15) << maxParticles << "; raise dx or use fewer wall layers";
        throw Error(located(file, 0, what.str()));
    }
    if (!(e.bytes <= availableBytes)) {
        what << " needing about " << humanBytes(e.bytes) << ", more than the " << humanBytes(availableBytes)
             << " of memory available (MemAvailable in /proc/meminfo, or ulimit -v when lower); raise dx or use fewer "
                "wall layers";
        throw Error(located(file, 0, what.str()));
    }
}

namespace {

// The value of `key` in a /proc file of "key: value kB" lines, in bytes; infinity when absent.
double procKilobytes(const char* file, const std::string& key)
{
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
        if (line.compare(0, key.size(), key) != 0) continue;
        std::istringstream fields(line.substr(key.size()));
        double kiB = 0.0;
        if (fields >> kiB) return kiB * 1024.0;
    }
    return std::numeric_limits<double>::infinity();
}

} // namespace

double availableMemoryBytes()
{
    double available = procKilobytes("/proc/meminfo", "MemAvailable:");
    rlimit limit{};
    if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
        const double used = procKilobytes("/proc/self/status", "VmSize:");
        const double room = static_cast<double>(limit.rlim_cur) - (std::isfinite(used) ? used : 0.0);
        available = std::min(available, std::max(room, 0.0));
    }
    return available;
}

template <int D>
ParticleSet<D> buildInitialState(const SetupSettings<D>& setup, const FluidProperties<D>& fluid, double hdx,
                                 SetupSummary& summary)
{
    summary = SetupSummary{};
    summary.dx = setup.dx;
    summary.h = hdx * setup.dx;
    summary.wallLayers = wallLayers<D>(setup, hdx);
    const double cellVolume = std::pow(setup.dx, D);
    const double mass = fluid.rho0 * cellVolume;
    summary.particleMass = mass;   // at rho0; a fluid particle's mass is rho dx^d

    std::array<AxisLattice, D> axes;
    for (int a = 0; a < D; ++a)
        axes[a] = axisLattice(setup.domainMin[a], setup.domainMax[a], setup.dx, setup.periodic[a] ? 0 : summary.wallLayers);

    std::vector<RegionFields<D>> fields;
    for (const auto& r : setup.regions) fields.push_back(compileRegion(r, setup.file, fluid));
    summary.regionCounts.clear();
    for (const auto& r : setup.regions) summary.regionCounts.emplace_back(r.name, 0);

    const Vec<D> up = fluid.g.norm() > 0.0 ? Vec<D>(-fluid.g.normalized()) : Vec<D>::Zero();
    ParticleSet<D> set;
    ParticleSet<D> walls;
    forEachLatticeNode<D>(axes, [&](const Vec<D>& r, bool interior) {
        if (!interior) {
            walls.add(r, Vec<D>::Zero(), fluid.rho0, 0.0, mass, Kind::wall);
            return;
        }
        for (std::size_t k = 0; k < setup.regions.size(); ++k) {
            if (!setup.regions[k].contains(r)) continue;
            const RegionFields<D>& f = fields[k];
            Vec<D> u;
            for (int a = 0; a < D; ++a) u[a] = f.velocity[a](r);
            const double p = setup.regions[k].hydrostatic ? fluid.rho0 * fluid.g.norm() * (f.top - r.dot(up)) : f.pressure(r);
            // m = rho dx^d: every particle starts with the volume dx^d of its lattice cell, so the
            // particle distribution and the density agree (with m = rho0 dx^d a hydrostatic column
            // on a uniform lattice carries a spurious force 2 p grad(n V) and settles about 3 % too
            // high in pressure at the bottom).
            const double rho = fluid.density(p);
            if (!(rho > 0.0) || !std::isfinite(rho)) {
                std::ostringstream what;
                what << "region '" << setup.regions[k].name << "': the initial pressure " << p << " Pa at ("
                     << r.transpose() << ") gives the density " << rho
                     << " kg/m^3 and so a mass that is not positive; raise the pressure";
                throw Error(located(setup.file, setup.regions[k].line, what.str()));
            }
            set.add(r, u, rho, p, rho * cellVolume, Kind::fluid);
            ++summary.regionCounts[k].second;
            return;   // the first region that contains a node owns it
        }
    });
    if (setup.perturbation > 0.0) {
        // In lattice order from the seed; 53 bits of each draw, so every library gives the same.
        std::mt19937_64 draw(setup.perturbationSeed);
        const double amplitude = setup.perturbation * setup.dx;
        for (Vec<D>& r : set.position)
            for (int a = 0; a < D; ++a) r[a] += amplitude * (2.0 * double(draw() >> 11) * 0x1.0p-53 - 1.0);
    }
    summary.fluidParticles = set.size();
    summary.wallParticles = walls.size();
    if (set.size() == 0) throw Error(setup.file + ": the regions contain no lattice node: no fluid particles (check dx and the region sizes)");
    for (std::size_t i = 0; i < walls.size(); ++i)
        set.add(walls.position[i], walls.velocity[i], walls.density[i], walls.pressure[i], walls.mass[i], Kind::wall);

    summary.fluidVolume = static_cast<double>(summary.fluidParticles) * cellVolume;
    double total = 0.0;
    for (std::size_t i = 0; i < summary.fluidParticles; ++i) total += set.mass[i];
    summary.fluidMass = total;
    summary.memoryBytes = solverBytesPerParticle(D) * static_cast<double>(set.size());
    return set;
}

void printSummary(std::ostream& os, const SetupSummary& s, int dimension)
{
    const char* unit = dimension == 2 ? "m^2" : "m^3";
    const char* massUnit = dimension == 2 ? "kg/m" : "kg";
    os << "Case set-up summary (" << dimension << "D)\n" << std::setprecision(6)
       << "  fluid particles      " << s.fluidParticles << '\n';
    for (const auto& [name, n] : s.regionCounts) os << "    region " << std::left << std::setw(12) << name << std::right << n << '\n';
    os << "  wall particles       " << s.wallParticles << " (" << s.wallLayers << " layers)\n"
       << "  dx                   " << s.dx << " m\n"
       << "  h                    " << s.h << " m (support 2h = " << 2.0 * s.h << " m)\n"
       << "  particle mass        " << s.particleMass << ' ' << massUnit << '\n'
       << "  fluid volume         " << s.fluidVolume << ' ' << unit << '\n'
       << "  fluid mass           " << s.fluidMass << ' ' << massUnit << '\n'
       << "  memory estimate      " << s.memoryBytes / 1048576.0 << " MiB (solver state)\n";
}

template SetupEstimate estimateSetup<2>(const SetupSettings<2>&, double);
template SetupEstimate estimateSetup<3>(const SetupSettings<3>&, double);
template ParticleSet<2> buildInitialState<2>(const SetupSettings<2>&, const FluidProperties<2>&, double, SetupSummary&);
template ParticleSet<3> buildInitialState<3>(const SetupSettings<3>&, const FluidProperties<3>&, double, SetupSummary&);

} // namespace sph
