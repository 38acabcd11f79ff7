// Probes<D>: reading the probe settings, the Shepard interpolation at points, the rows.
#include "functionObjects/probes.hpp"

#include "case/caseDirectory.hpp"
#include "dictionary/dictionary.hpp"
#include "solver/rankDistribution.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sph {

namespace {

const std::vector<std::string> probeFields{"p", "u"};

std::vector<std::string> readFields(const Dictionary& dict)
{
    if (!dict.found("fields")) return probeFields;
    const std::vector<std::string> fields = dict.get<std::vector<std::string>>("fields");
    const Token& list = dict.entry("fields").tokens.front();   // get<> checked: one list
    if (fields.empty()) dict.fail(list.line, "no fields listed in '" + dict.path() + ".fields'; valid fields are: (p u)");
    for (std::size_t k = 0; k < fields.size(); ++k) {
        const int line = list.items[k].line;
        if (std::find(probeFields.begin(), probeFields.end(), fields[k]) == probeFields.end())
            dict.fail(line, "unknown probe field '" + fields[k] + "' in '" + dict.path() +
                                ".fields'; valid fields are: (p u)");
        if (std::find(fields.begin(), fields.begin() + std::ptrdiff_t(k), fields[k]) != fields.begin() + std::ptrdiff_t(k))
            dict.fail(line, "probe field '" + fields[k] + "' listed twice in '" + dict.path() + ".fields'");
    }
    return fields;
}

template <int D> std::vector<std::string> columnNames(const std::vector<std::string>& fields, std::size_t points)
{
    std::vector<std::string> columns;
    for (const std::string& f : fields) {
        for (std::size_t k = 0; k < points; ++k) {
            if (f == "p") {
                columns.push_back("p_" + std::to_string(k));
            } else {
                for (int a = 0; a < D; ++a) columns.push_back(std::string("u") + char('x' + a) + "_" + std::to_string(k));
            }
        }
    }
    return columns;
}

template <int D> std::vector<std::string> notes(const std::string& name, const std::vector<Vec<D>>& points)
{
    std::vector<std::string> out{
        "probes '" + name + "': Shepard-interpolated fluid values sum_j f_j W V_j / sum_j W V_j over fluid particles within 2h",
        "a point with no fluid particle within 2h reports p = 0 and u = 0"};
    for (std::size_t k = 0; k < points.size(); ++k) {
        std::ostringstream os;
        os.precision(12);
        os << "point " << k << " (";
        for (int a = 0; a < D; ++a) os << (a ? " " : "") << points[k][a];
        os << ")";
        out.push_back(os.str());
    }
    return out;
}

template <int D> std::vector<Vec<D>> readPoints(const Dictionary& dict)
{
    // get<> names the line and the item of a point with the wrong number of components.
    std::vector<Vec<D>> points = dict.get<std::vector<Vec<D>>>("points");
    if (points.empty()) dict.fail(dict.entry("points").line, "no points listed in '" + dict.path() + ".points'");
    return points;
}

} // namespace

template <int D>
ProbeValues<D> interpolateAtPoints(const SolverView<D>& view, const std::vector<Vec<D>>& points)
{
    const ParticleSet<D>& set = *view.particles;
    const double support2 = view.kernel->supportSquared();
    ProbeValues<D> out;
    out.p.assign(points.size(), 0.0);
    out.u.assign(points.size(), Vec<D>::Zero());
    for (std::size_t k = 0; k < points.size(); ++k) {
        double gamma = 0.0, sumP = 0.0;
        Vec<D> sumU = Vec<D>::Zero();
        view.cells->forEachNeighbourOf(points[k], set.position, [&](std::size_t j, const Vec<D>&, double r2) {
            if (r2 >= support2 || set.kind[j] != Kind::fluid) return;
            const double wv = view.kernel->value(std::sqrt(r2)) * set.mass[j] / set.density[j];
            gamma += wv;
            sumP += wv * set.pressure[j];
            sumU += wv * set.velocity[j];
        });
        if (gamma > 0.0) {
            out.p[k] = sumP / gamma;
            out.u[k] = sumU / gamma;
        }
    }
    if (view.ranks) {
        // The rank that owns the point has all its neighbours (own and halo copies): its values
        // are the serial run's; the others add zeros to them.
        std::vector<double> values;
        for (std::size_t k = 0; k < points.size(); ++k) {
            const bool mine = view.ranks->decomposition().owner(points[k]) == view.ranks->comm().rank();
            values.push_back(mine ? out.p[k] : 0.0);
            for (int a = 0; a < D; ++a) values.push_back(mine ? out.u[k][a] : 0.0);
        }
        values = view.ranks->comm().sum(values);
        for (std::size_t k = 0; k < points.size(); ++k) {
            out.p[k] = values[(D + 1) * k];
            for (int a = 0; a < D; ++a) out.u[k][a] = values[(D + 1) * k + 1 + std::size_t(a)];
        }
    }
    return out;
}

template <int D>
Probes<D>::Probes(std::string name, const Dictionary& dict, const CaseDirectory& caseDir, double startTime)
    : name_(std::move(name)), points_(readPoints<D>(checkFunctionObjectKeys(dict, {"points", "fields"}))),
      fields_(readFields(dict)), schedule_(readWriteInterval(dict)),
      file_(caseDir.root(), name_, startTime, columnNames<D>(fields_, points_.size()), notes<D>(name_, points_))
{
}

template <int D> void Probes<D>::execute(const SolverView<D>& view)
{
    if (!schedule_.due(view.time)) return;
    const ProbeValues<D> values = interpolateAtPoints(view, points_);
    std::vector<double> row;
    for (const std::string& f : fields_) {
        for (std::size_t k = 0; k < points_.size(); ++k) {
            if (f == "p") {
                row.push_back(values.p[k]);
            } else {
                for (int a = 0; a < D; ++a) row.push_back(values.u[k][a]);
            }
        }
    }
    file_.write(view.time, row);
}

template struct ProbeValues<2>;
template struct ProbeValues<3>;
template ProbeValues<2> interpolateAtPoints<2>(const SolverView<2>&, const std::vector<Vec<2>>&);
template ProbeValues<3> interpolateAtPoints<3>(const SolverView<3>&, const std::vector<Vec<3>>&);
template class Probes<2>;
template class Probes<3>;

} // namespace sph
