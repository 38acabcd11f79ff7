// Front<D>: the furthest fluid particle along a direction, with and without isolated particles.
#include "functionObjects/front.hpp"

#include "case/caseDirectory.hpp"
#include "solver/rankDistribution.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace sph {

namespace {

template <int D> Vec<D> readDirection(const Dictionary& dict)
{
    const Vec<D> d = dict.get<Vec<D>>("direction");
    if (!(d.norm() > 0.0) || !d.allFinite())
        dict.fail(dict.entry("direction").line, "direction of function object '" + dict.path() + "' must be non-zero");
    return d.normalized();
}

template <int D> std::string describe(const std::string& name, const Vec<D>& e)
{
    std::ostringstream os;
    os.precision(12);
    os << "front '" << name << "': max of r.e over fluid particles, e = (";
    for (int a = 0; a < D; ++a) os << (a ? " " : "") << e[a];
    os << "); frontConnected: the same over fluid particles with at least 3 fluid neighbours within 2h";
    return os.str();
}

} // namespace

template <int D>
FrontPosition frontOf(const SolverView<D>& view, std::vector<std::pair<double, std::size_t>>& fluid, int minNeighbours,
                      double none);

template <int D>
FrontPosition frontPosition(const SolverView<D>& view, const Vec<D>& unitDirection, int minNeighbours)
{
    const ParticleSet<D>& set = *view.particles;
    std::vector<std::pair<double, std::size_t>> fluid;
    fluid.reserve(set.size());
    for (std::size_t i = 0; i < set.size(); ++i)
        if (set.kind[i] == Kind::fluid && (!view.ranks || view.ranks->owns(i)))
            fluid.emplace_back(set.position[i].dot(unitDirection), i);
    FrontPosition f;
    if (view.ranks) {
        // Each rank's furthest own particle and furthest connected one (its neighbours, halo
        // copies included, are the serial run's); the run's are the largest of those.
        FrontPosition mine = frontOf(view, fluid, minNeighbours, -HUGE_VAL);
        const Communicator& comm = view.ranks->comm();
        f.front = comm.max(mine.front);
        f.connected = comm.max(mine.connected);
        if (f.front == -HUGE_VAL) f.front = 0.0;
        if (f.connected == -HUGE_VAL) f.connected = 0.0;
        return f;
    }
    return frontOf(view, fluid, minNeighbours, 0.0);
}

template <int D>
FrontPosition frontOf(const SolverView<D>& view, std::vector<std::pair<double, std::size_t>>& fluid, int minNeighbours,
                      double none)
{
    const ParticleSet<D>& set = *view.particles;
    FrontPosition f{none, none};
    if (fluid.empty()) return f;
    // Furthest first; the neighbour count is needed only until a connected particle is found.
    std::sort(fluid.begin(), fluid.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    f.front = fluid.front().first;
    const double support2 = view.kernel->supportSquared();
    for (const auto& [reach, i] : fluid) {
        int neighbours = 0;
        view.cells->forEachNeighbour(i, set.position, [&](std::size_t j, const Vec<D>&, double r2) {
            neighbours += (j != i && r2 < support2 && set.kind[j] == Kind::fluid);
        });
        if (neighbours >= minNeighbours) {
            f.connected = reach;
            break;
        }
    }
    return f;
}

template <int D>
Front<D>::Front(std::string name, const Dictionary& dict, const CaseDirectory& caseDir, double startTime)
    : name_(std::move(name)), direction_(readDirection<D>(checkFunctionObjectKeys(dict, {"direction"}))),
      schedule_(readWriteInterval(dict)),
      file_(caseDir.root(), name_, startTime, {"front", "frontConnected"},
            {describe<D>(name_, direction_), "positions of particle centres [m]; 0 when no particle qualifies"})
{
}

template <int D> void Front<D>::execute(const SolverView<D>& view)
{
    if (!schedule_.due(view.time)) return;
    const FrontPosition f = frontPosition(view, direction_);
    file_.write(view.time, {f.front, f.connected});
}

template FrontPosition frontPosition<2>(const SolverView<2>&, const Vec<2>&, int);
template FrontPosition frontPosition<3>(const SolverView<3>&, const Vec<3>&, int);
template class Front<2>;
template class Front<3>;

} // namespace sph
