// The energy budget columns, file, summary and plot (budget.hpp).
#include "budget.hpp"

#include "case/timeName.hpp"
#include "core/error.hpp"
#include "functionObjects/datFile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>

namespace sph::budget {

namespace fs = std::filesystem;

const std::vector<std::string>& budgetColumns()
{
    static const std::vector<std::string> c{"EK",        "EP",        "EC",        "WNF",           "QV",
                                            "Qomega",    "EFS",       "QN",        "QNresidual",    "EK/dE",
                                            "EP/dE",     "WNF/dE",    "QV/dE",     "Qomega/dE",     "QN/dE",
                                            "QNresidual/dE", "Qtotal/dE"};
    return c;
}

double Budget::value(std::size_t row, const std::string& column) const
{
    const auto& c = budgetColumns();
    for (std::size_t k = 0; k < c.size(); ++k)
        if (c[k] == column) return rows[row][k];
    throw Error("energyBudget: no column " + column);
}

Budget computeBudget(const EnergyLog& log, double dE)
{
    const auto& EK = log.column("EK");
    const auto& EP = log.column("EP");
    const auto& EC = log.column("EC");
    const auto& WNF = log.column("WNF");
    const auto& QV = log.column("QV");
    const auto& Qomega = log.column("Qomega");
    const auto& QN = log.column("QN");
    Budget b;
    b.dE = dE;
    b.time = log.time;
    auto lastOf = [&](const char* c) {
        const auto it = log.values.find(c);
        return it != log.values.end() ? std::optional<double>(it->second.back()) : std::nullopt;
    };
    b.qomegaWall = lastOf("Qomega_wall");
    b.qvEddy = lastOf("QV_eddy");
    b.qomegaEddy = lastOf("Qomega_eddy");
    b.leftOut = log.leftOut;
    const double e0 = EK[0] + EP[0] + EC[0];
    for (std::size_t k = 0; k < log.time.size(); ++k) {
        const double residual = EK[k] + EP[k] + EC[k] - e0 - WNF[k] - QV[k];
        b.rows.push_back({EK[k], EP[k], EC[k], WNF[k], QV[k], Qomega[k], QV[k] - Qomega[k], QN[k], residual,
                          (EK[k] - EK[0]) / dE, (EP[k] - EP[0]) / dE, WNF[k] / dE, QV[k] / dE, Qomega[k] / dE,
                          QN[k] / dE, residual / dE, (QV[k] + QN[k]) / dE});
    }
    return b;
}

fs::path writeBudget(const fs::path& caseRoot, const Budget& b, const ReferenceEnergy& ref)
{
    char inputs[512];
    std::snprintf(inputs, sizeof inputs,
                  "dE = rho L H W (A Omega)^2 / 2 = %.6g J (rho %g, L %g, H %g, W %g from %s; A %g, f %g from %s)", b.dE,
                  ref.rho0, ref.L, ref.H, ref.W, ref.lengthsFrom.c_str(), ref.amplitude, ref.frequency,
                  ref.motionFrom.c_str());
    DatFile file(caseRoot, "energyBudget", b.time.front(), budgetColumns(),
                 {"energyBudget: [EK+EP](t) - [EK+EP](t0) - WNF = QV + QN (seed Eq. 4, with EC added to both sides' "
                  "bookkeeping: QNresidual = [EK+EP+EC](t) - [EK+EP+EC](t0) - WNF - QV), QV = Qomega + EFS (Eq. 5)",
                  "QN: explicit numerical dissipation from the diffusive terms' powers; Qtotal = QV + QN; "
                  "dissipations negative; EK/dE, EP/dE: changes from t0",
                  inputs});
    for (std::size_t k = 0; k < b.time.size(); ++k) file.write(b.time[k], b.rows[k]);
    return file.path();
}

namespace {

// The share of T a last period may lack and still be reported (printSummary).
constexpr double shortLastPeriod = 0.01;
// The closure gap |QN - QNresidual| / dE above which the summary says the budget is not closed
// (issue 6's aim: the time-integration and bookkeeping error below 1 % of dE).
constexpr double closureAim = 0.01;

// Column c of b at time t, linear between rows (clamped to the ends).
double at(const Budget& b, const std::string& c, double t)
{
    if (t <= b.time.front()) return b.value(0, c);
    for (std::size_t k = 1; k < b.time.size(); ++k) {
        if (t <= b.time[k]) {
            const double s = (t - b.time[k - 1]) / (b.time[k] - b.time[k - 1]);
            return (1.0 - s) * b.value(k - 1, c) + s * b.value(k, c);
        }
    }
    return b.value(b.time.size() - 1, c);
}

} // namespace

void printSummary(std::ostream& os, const std::string& caseName, const Budget& b, const ReferenceEnergy& ref)
{
    char line[256];
    const std::size_t last = b.time.size() - 1;
    os << "Energy budget of " << caseName << " from t = " << timeName(b.time.front()) << " to "
       << timeName(b.time[last]) << " s\n";
    std::snprintf(line, sizeof line, "  dE = rho L H W (A Omega)^2 / 2 = %.6g J  (rho %g, L %g, H %g, W %g; A %g, f %g Hz)\n",
                  b.dE, ref.rho0, ref.L, ref.H, ref.W, ref.amplitude, ref.frequency);
    os << line;
    if (!b.leftOut.empty()) {
        os << "  (the log's restart segments do not all have the columns";
        for (const std::string& c : b.leftOut) os << ' ' << c;
        os << ": a run continued with another sphFoam version; they are left out)\n";
    }
    const double qtotal = b.value(last, "QV") + b.value(last, "QN");
    auto share = [&](double q) { return qtotal != 0.0 ? 100.0 * q / qtotal : 0.0; };
    os << "  at the end (/dE, and share of Qtotal):\n";
    for (const char* c : {"WNF", "QV", "Qomega", "EFS", "QN", "QNresidual"}) {
        const double q = b.value(last, c);
        std::snprintf(line, sizeof line, "    %-11s %12.5g  %8.2f %%\n", c, q / b.dE, share(q));
        os << line;
        auto part = [&](const char* name, const std::optional<double>& q, const char* what) {
            if (!q) return;
            std::snprintf(line, sizeof line, "    %-11s %12.5g  %8.2f %%  (%s)\n", name, *q / b.dE, share(*q), what);
            os << line;
        };
        if (std::string(c) == "QV") part("QV_eddy", b.qvEddy, "the part of QV the LES eddy viscosity does");
        if (std::string(c) == "Qomega") {
            // the particles next to walls: their curl sees the walls' ghost velocities (docs/results/heaveSloshing.md)
            part("Qomega_wall", b.qomegaWall, "the part of Qomega next to walls");
            part("Qomega_eddy", b.qomegaEddy, "the part of Qomega the LES eddy viscosity does");
        }
    }
    const double gap = std::abs(b.value(last, "QN") - b.value(last, "QNresidual")) / b.dE;
    std::snprintf(line, sizeof line, "    %-11s %12.5g\n    |QN - QNresidual| / dE = %.3g\n", "Qtotal", qtotal / b.dE, gap);
    os << line;
    if (gap > closureAim)
        os << "    (above 1 % of dE, the study's aim: the run's time-integration error; a smaller cfl\n"
              "     (system/controlDict) closes it, docs/results/heaveSloshing.md \"Results\")\n";
    const double T = ref.period();
    // A last period that the run ends less than 1 % of T short of (an endTime rounded to the
    // digits one types: 25 T = 3.84025 s run to 3.84 s) is reported up to the last time.
    const double periods = (b.time[last] - b.time.front()) / T;
    const double whole = std::floor(periods + shortLastPeriod);
    constexpr double maxCycles = 100000;   // a table longer than any run's (and an int holds it)
    if (!(whole >= 1.0)) return;
    if (!(whole <= maxCycles)) {
        os << "  per heave period: " << whole << " periods of T = " << T
           << " s, more than the table shows (100000); check the frequency in constant/motionProperties\n";
        return;
    }
    const int cycles = static_cast<int>(whole);
    os << "  per heave period T = " << T << " s (increments /dE):\n";
    std::snprintf(line, sizeof line, "    %5s %10s %10s %10s %10s %10s %10s %10s\n", "cycle", "t_end", "WNF", "QV",
                  "Qomega", "EFS", "QN", "Qtotal");
    os << line;
    for (int k = 0; k < cycles; ++k) {
        const double t0 = b.time.front() + k * T, t1 = std::min(t0 + T, b.time[last]);
        auto d = [&](const char* c) { return (at(b, c, t1) - at(b, c, t0)) / b.dE; };
        std::snprintf(line, sizeof line, "    %5d %10.4g %10.4g %10.4g %10.4g %10.4g %10.4g %10.4g\n", k + 1, t1, d("WNF"),
                      d("QV"), d("Qomega"), d("EFS"), d("QN"), d("QV") + d("QN"));
        os << line;
    }
    if (const double missing = cycles - periods; missing > 1e-6) {
        std::snprintf(line, sizeof line, "    (cycle %d ends at the last time, %.2g %% of T short of a whole period)\n",
                      cycles, 100.0 * missing);
        os << line;
    }
}

namespace {

// The toolkit's etc folder, by the rule of etc/sphFoamEtc: $SPH_ETC when set, else
// share/sphFoam/etc beside the folder of this executable (an install prefix P: P/bin ->
// P/share/sphFoam/etc; the build tree: build/bin -> build/share/sphFoam/etc, a link to etc/).
fs::path etcFolder()
{
    if (const char* etc = std::getenv("SPH_ETC"); etc && *etc) return fs::path(etc);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe.parent_path().parent_path() / "share/sphFoam/etc";
}

std::string quoted(const std::string& s)
{
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

} // namespace

bool plot(std::ostream& os, const std::vector<std::string>& arguments, const fs::path& png)
{
    const fs::path etc = etcFolder();
    const fs::path script = etc / "plot/energyBudget.py";
    if (etc.empty() || !fs::exists(script)) {
        os << "Skipping the plot: " << script.string()
           << " not found (set SPH_ETC to the toolkit's etc folder, share/sphFoam/etc of an install)\n";
        return false;
    }
    // etc/python decides the interpreter (SPH_PYTHON, else Debian's python3, else python3 on PATH).
    const std::string python = quoted((etc / "python").string());
    if (std::system((python + " -c 'import matplotlib' > /dev/null 2>&1").c_str()) != 0) {
        os << "Skipping the plot: etc/python (SPH_PYTHON, else /usr/bin/python3) has no matplotlib "
              "(python3-matplotlib), needed for "
           << png.filename().string() << '\n';
        return false;
    }
    std::string command = python + " " + quoted(script.string()) + " " + quoted(png.string());
    for (const std::string& a : arguments) command += " " + quoted(a);
    command += " 2>&1";
    if (std::system(command.c_str()) != 0) throw Error("the plot script failed: " + command);
    os << "Wrote " << png.string() << '\n';
    return true;
}

} // namespace sph::budget
