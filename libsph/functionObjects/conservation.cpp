// Conservation<D>: fluid totals and their drift from the first call.
#include "functionObjects/conservation.hpp"

#include "case/caseDirectory.hpp"
#include "solver/rankDistribution.hpp"

namespace sph {

namespace {

template <int D> std::vector<std::string> columnNames()
{
    std::vector<std::string> c{"mass"};
    for (int a = 0; a < D; ++a) c.push_back(std::string("momentum_") + char('x' + a));
    c.insert(c.end(), {"volume", "volumeError", "massError"});
    return c;
}

double relative(double value, double reference)
{
    return reference != 0.0 ? value / reference - 1.0 : 0.0;
}

} // namespace

template <int D> FluidTotals<D> fluidTotals(const ParticleSet<D>& set, const std::uint8_t* own)
{
    FluidTotals<D> t;
    for (std::size_t i = 0; i < set.size(); ++i) {
        if (set.kind[i] != Kind::fluid || (own && !own[i])) continue;
        t.mass += set.mass[i];
        t.momentum += set.mass[i] * set.velocity[i];
        t.volume += set.mass[i] / set.density[i];
    }
    return t;
}

template <int D>
Conservation<D>::Conservation(std::string name, const Dictionary& dict, const CaseDirectory& caseDir,
                              double startTime)
    : name_(std::move(name)), schedule_(readWriteInterval(checkFunctionObjectKeys(dict, {}))),
      file_(caseDir.root(), name_, startTime, columnNames<D>(),
            {"conservation '" + name_ + "': totals over fluid particles: mass = sum m, momentum = sum m u, "
                                        "volume = sum m/rho",
             "volumeError = volume/volume(start) - 1, massError = mass/mass(start) - 1 (start = first row)"})
{
}

template <int D> void Conservation<D>::execute(const SolverView<D>& view)
{
    if (!schedule_.due(view.time)) return;
    FluidTotals<D> t = fluidTotals(*view.particles, view.ranks ? view.ranks->own().data() : nullptr);
    if (view.ranks) {
        std::vector<double> v{t.mass, t.volume};
        for (int a = 0; a < D; ++a) v.push_back(t.momentum[a]);
        v = view.ranks->comm().sum(v);
        t.mass = v[0];
        t.volume = v[1];
        for (int a = 0; a < D; ++a) t.momentum[a] = v[2 + std::size_t(a)];
    }
    if (!haveReference_) {
        haveReference_ = true;
        mass0_ = t.mass;
        volume0_ = t.volume;
    }
    std::vector<double> row(D + 4);
    row[0] = t.mass;
    for (int a = 0; a < D; ++a) row[std::size_t(a) + 1] = t.momentum[a];
    row[D + 1] = t.volume;
    row[D + 2] = relative(t.volume, volume0_);
    row[D + 3] = relative(t.mass, mass0_);
    file_.write(view.time, row);
}

template FluidTotals<2> fluidTotals<2>(const ParticleSet<2>&, const std::uint8_t*);
template FluidTotals<3> fluidTotals<3>(const ParticleSet<3>&, const std::uint8_t*);
template class Conservation<2>;
template class Conservation<3>;

} // namespace sph
