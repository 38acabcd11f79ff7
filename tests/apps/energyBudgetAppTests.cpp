// energyBudget as a user runs it on a short, coarse copy of tutorials/heaveSloshing2D: the
// contract's columns and header, dE from the case dictionaries (and from system/energyBudgetDict),
// the summary, -compare, and the clear errors (no energy log, no heave motion).
#include "runTool.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <functional>
#include <numbers>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
using sphTest::copyTutorial;
using sphTest::readText;
using sphTest::runTool;

namespace {

// A copy of the heave tutorial with its 0/ set up (energyBudget takes L, H, W from the time folders).
fs::path setUpHeave(const std::string& tag)
{
    const fs::path c = copyTutorial("heaveSloshing2D", tag);
    REQUIRE(runTool("caseSetup", "-case '" + c.string() + "' -noVTK").exitCode == 0);
    return c;
}

// A heave case run for `endTime` with deltaSPH at dx = 0.005 (20 x 10 particles).
fs::path heaveRun(const std::string& tag, const std::string& model = "deltaSPH")
{
    const fs::path c = copyTutorial("heaveSloshing2D", tag);
    const std::string q = "'" + c.string() + "'";
    REQUIRE(runTool("caseSetup", "-case " + q + " -noVTK -set dx=0.005").exitCode == 0);
    const auto r = runTool("sphFoam", "-case " + q + " -noVTK -set endTime=0.04 -set writeInterval=0.02 -set model=" +
                                          model + " -set les=off");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    return c;
}

struct Table {
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
};

Table readTable(const fs::path& file)
{
    Table t;
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("# time", 0) == 0) {
            std::istringstream w(line.substr(1));
            for (std::string s; w >> s;) t.columns.push_back(s);
        } else if (!line.empty() && line[0] != '#') {
            std::istringstream w(line);
            std::vector<double> row;
            for (double v; w >> v;) row.push_back(v);
            t.rows.push_back(row);
        }
    }
    return t;
}

double column(const Table& t, std::size_t row, const std::string& name)
{
    for (std::size_t k = 0; k < t.columns.size(); ++k)
        if (t.columns[k] == name) return t.rows.at(row).at(k);
    FAIL("no column " << name);
    return 0.0;
}

// energyBudget's summary of case c with an energy log of the columns time EK EP EC WNF QV Qomega QN,
// rows + 1 rows: row(k) gives row k's values.
std::string summaryOfLog(const fs::path& c, int rows, const std::function<std::vector<double>(int)>& row)
{
    fs::create_directories(c / "postProcessing/energy/0");
    {
        std::ofstream log(c / "postProcessing/energy/0/energy.dat");
        log.precision(15);
        log << "# time EK EP EC WNF QV Qomega QN\n";
        for (int k = 0; k <= rows; ++k) {
            for (double v : row(k)) log << v << ' ';
            log << '\n';
        }
    }
    const auto r = runTool("energyBudget", "-case '" + c.string() + "' -noPlot");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    return r.output;
}

} // namespace

TEST_CASE("energyBudget: the contract's columns, dE from the dictionaries, summary", "[apps][energyBudget]")
{
    const fs::path c = heaveRun("budget");
    const auto r = runTool("energyBudget", "-case '" + c.string() + "' -noPlot");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    const fs::path file = c / "postProcessing/energyBudget/0/energyBudget.dat";
    REQUIRE(fs::exists(file));
    const Table t = readTable(file);
    const std::vector<std::string> contract{"time",      "EK",        "EP",        "EC",        "WNF",
                                            "QV",        "Qomega",    "EFS",       "QN",        "QNresidual",
                                            "EK/dE",     "EP/dE",     "WNF/dE",    "QV/dE",     "Qomega/dE",
                                            "QN/dE",     "QNresidual/dE", "Qtotal/dE"};
    CHECK(t.columns == contract);
    REQUIRE(t.rows.size() > 10);   // every solver step (the energy object has no writeInterval here)
    // dE = rho L H W (A Omega)^2 / 2 of the tutorial: rho0 1000, L 0.1, H 0.05, W 1, A 0.057, f 6.51
    const double aw = 0.057 * 2.0 * std::numbers::pi * 6.51;
    const double dE = 0.5 * 1000.0 * 0.1 * 0.05 * aw * aw;
    const std::size_t last = t.rows.size() - 1;
    CHECK(column(t, last, "WNF") / column(t, last, "WNF/dE") == Approx(dE).epsilon(1e-9));
    CHECK(column(t, last, "EFS") == Approx(column(t, last, "QV") - column(t, last, "Qomega")).epsilon(1e-12));
    CHECK(column(t, last, "Qtotal/dE") ==
          Approx((column(t, last, "QV") + column(t, last, "QN")) / dE).epsilon(1e-9));
    const double e0 = column(t, 0, "EK") + column(t, 0, "EP") + column(t, 0, "EC");
    const double e1 = column(t, last, "EK") + column(t, last, "EP") + column(t, last, "EC");
    CHECK(column(t, last, "QNresidual") ==
          Approx(e1 - e0 - column(t, last, "WNF") - column(t, last, "QV")).epsilon(1e-9));
    CHECK(column(t, last, "QN") < 0.0);
    CHECK(std::abs(column(t, last, "QN") - column(t, last, "QNresidual")) < 0.01 * std::abs(column(t, last, "WNF")));
    CHECK(readText(file).find("from 0.04/particles.h5") != std::string::npos);   // the latest time folder
    CHECK(r.output.find("dE = rho L H W (A Omega)^2 / 2 = 13.5") != std::string::npos);
    CHECK(r.output.find("QNresidual") != std::string::npos);
    CHECK(r.output.find("Qomega_wall") != std::string::npos);   // the energy log has the near-wall part

    // L H W from system/energyBudgetDict: dE scales with them.
    std::ofstream(c / "system/energyBudgetDict") << "energyBudget { L 0.2; H 0.05; W 2; }\n";
    const auto r2 = runTool("energyBudget", "-case '" + c.string() + "' -noPlot");
    INFO(r2.output);
    REQUIRE(r2.exitCode == 0);
    const Table t2 = readTable(file);
    CHECK(column(t2, last, "WNF") / column(t2, last, "WNF/dE") == Approx(4.0 * dE).epsilon(1e-9));
    CHECK(readText(file).find("from system/energyBudgetDict") != std::string::npos);

    // -compare writes one PNG (or says why not) and each case's budget.
    fs::remove(c / "system/energyBudgetDict");
    const auto rc = runTool("energyBudget", "-case '" + c.parent_path().string() + "' -compare '" + c.string() + "' '" +
                                                c.string() + "'");
    INFO(rc.output);
    REQUIRE(rc.exitCode == 0);
    const bool plotted = fs::exists(c.parent_path() / "energyBudgetCompare.png");
    CHECK((plotted || rc.output.find("Skipping the plot") != std::string::npos));
    fs::remove_all(c.parent_path());
}

TEST_CASE("energyBudget: clear errors without an energy log or a heave motion", "[apps][energyBudget]")
{
    const fs::path c = setUpHeave("budgetError");
    const std::string q = "'" + c.string() + "'";
    const auto noLog = runTool("energyBudget", "-case " + q + " -noPlot");
    CHECK(noLog.exitCode != 0);
    CHECK(noLog.output.find("energyBudget: error: no energy log") != std::string::npos);
    CHECK(noLog.output.find("postProcessing/energy/<startTime>/energy.dat") != std::string::npos);

    // A log but no heave: dE cannot be determined.
    fs::create_directories(c / "postProcessing/energy/0");
    std::ofstream(c / "postProcessing/energy/0/energy.dat") << "# time EK EP EC WNF QV Qomega QN\n0 0 1 0 0 0 0 0\n";
    std::ofstream(c / "constant/motionProperties") << "type none;\n";
    const auto noHeave = runTool("energyBudget", "-case " + q + " -noPlot");
    CHECK(noHeave.exitCode != 0);
    CHECK(noHeave.output.find("heave amplitude A and frequency f") != std::string::npos);
    fs::remove_all(c.parent_path());
}

// The per-period table of a log whose every power is constant: WNF grows by 1 J per period, so each
// cycle's WNF increment is 1/dE. A last period the run ends short of by less than 1 % of T (an
// endTime of typed digits, 2 T = 0.30722 s run to 0.3072 s) is a row of its own, up to the last time.
TEST_CASE("energyBudget: the per-period table reports a last period cut short by less than 1 % of T",
          "[apps][energyBudget]")
{
    const fs::path c = setUpHeave("budgetCycles");
    const double T = 1.0 / 6.51;   // the tutorial's heave frequency
    auto summaryFor = [&](double endTime) {
        return summaryOfLog(c, 400, [&](int k) {
            const double t = endTime * k / 400;
            return std::vector<double>{t, 0, 0, 0, t / T, 0, 0, -t / T};
        });
    };
    const std::regex cycle2(R"(\n\s+2\s+\S+\s+(\S+))");
    std::smatch m;

    const std::string whole = summaryFor(2.0 * T);   // exactly two periods: no note
    INFO(whole);
    CHECK(whole.find("\n        1 ") != std::string::npos);
    REQUIRE(std::regex_search(whole, m, cycle2));
    CHECK(std::stod(m[1]) * 13.5897 == Approx(1.0).epsilon(1e-4));   // WNF increment 1 J over dE
    CHECK(whole.find("short of a whole period") == std::string::npos);

    const std::string typed = summaryFor(0.3072);   // 2 T - 0.3072 s = 0.013 % of T
    INFO(typed);
    REQUIRE(std::regex_search(typed, m, cycle2));
    CHECK(std::stod(m[1]) * 13.5897 == Approx(0.3072 / T - 1.0).epsilon(1e-4));   // up to the last time
    CHECK(typed.find("(cycle 2 ends at the last time, 0.013 % of T short of a whole period)") != std::string::npos);

    const std::string half = summaryFor(1.5 * T);   // half a period short: no second row
    INFO(half);
    CHECK(half.find("\n        1 ") != std::string::npos);
    CHECK_FALSE(std::regex_search(half, m, cycle2));
    CHECK(half.find("short of a whole period") == std::string::npos);
    fs::remove_all(c.parent_path());
}

// A run continued with a newer sphFoam logs more columns after the restart: the segments are joined
// on the columns they share (the integrals go on from the earlier segment's value), and the summary
// names the columns it left out. A log with the eddy parts prints them.
TEST_CASE("energyBudget: restart segments with different columns, and the eddy-viscosity parts", "[apps][energyBudget]")
{
    const fs::path c = setUpHeave("budgetColumns");
    const std::string q = "'" + c.string() + "'";
    const double dE = 13.5897;   // the tutorial's, J
    fs::create_directories(c / "postProcessing/energy/0");
    fs::create_directories(c / "postProcessing/energy/0.1");
    {
        std::ofstream a(c / "postProcessing/energy/0/energy.dat");
        a << "# time EK EP EC WNF QV Qomega QN\n";
        for (int k = 0; k <= 10; ++k) a << 0.01 * k << " 0 0 0 " << 0.1 * k << " " << -0.05 * k << " -0.01 " << -0.05 * k << "\n";
        // the newer version: its columns in another order, with the eddy parts
        std::ofstream b(c / "postProcessing/energy/0.1/energy.dat");
        b << "# time EK EP EC WNF QV QV_eddy Qomega QN Qomega_eddy\n";
        for (int k = 0; k <= 10; ++k)
            b << 0.1 + 0.01 * k << " 0 0 0 " << 0.1 * k << " " << -0.05 * k << " " << -0.02 * k << " -0.01 " << -0.05 * k
              << " -0.001\n";
    }
    auto r = runTool("energyBudget", "-case " + q + " -noPlot");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK(r.output.find("do not all have the columns QV_eddy Qomega_eddy") != std::string::npos);
    CHECK(r.output.find("QV_eddy  ") == std::string::npos);   // not a summary line: left out
    // WNF: 1 J in each segment, joined to 2 J
    const std::regex wnf(R"(\n\s+WNF\s+(\S+))");
    std::smatch m;
    REQUIRE(std::regex_search(r.output, m, wnf));
    CHECK(std::stod(m[1]) * dE == Approx(2.0).epsilon(1e-4));

    fs::remove_all(c / "postProcessing/energy/0");   // the newer segment alone: the parts are printed
    r = runTool("energyBudget", "-case " + q + " -noPlot");
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
    CHECK(r.output.find("do not all have the columns") == std::string::npos);
    const std::regex eddy(R"(\n\s+QV_eddy\s+(\S+)\s+(\S+) %  \(the part of QV the LES eddy viscosity does\))");
    REQUIRE(std::regex_search(r.output, m, eddy));
    CHECK(std::stod(m[1]) * dE == Approx(-0.2).epsilon(1e-4));
    CHECK(std::stod(m[2]) == Approx(100.0 * 0.2 / 1.0).epsilon(1e-4));   // share of Qtotal = QV + QN = -1 J
    CHECK(r.output.find("Qomega_eddy") != std::string::npos);
    fs::remove_all(c.parent_path());
}

// The summary says when QN and QNresidual differ by more than 1 % of dE (the study's aim), and is
// silent when they do not.
TEST_CASE("energyBudget: the summary names a closure gap above 1 % of dE", "[apps][energyBudget]")
{
    const fs::path c = setUpHeave("budgetGap");
    const double dE = 13.5897;   // the tutorial's, J
    auto summaryFor = [&](double gapOverDE) {
        // WNF = t J/s goes into QN; QN misses it by gapOverDE dE at the end, so QNresidual = -WNF.
        return summaryOfLog(c, 100, [&](int k) {
            const double t = 0.003 * k;
            return std::vector<double>{t, 0, 0, 0, t, 0, 0, -t + gapOverDE * dE * k / 100.0};
        });
    };
    const std::regex gapLine(R"(\|QN - QNresidual\| / dE = (\S+)\n)");
    std::smatch m;
    const std::string open = summaryFor(0.02);
    INFO(open);
    REQUIRE(std::regex_search(open, m, gapLine));
    CHECK(std::stod(m[1]) == Approx(0.02).epsilon(1e-3));
    CHECK(open.find("(above 1 % of dE, the study's aim: the run's time-integration error") != std::string::npos);
    const std::string closed = summaryFor(0.005);
    INFO(closed);
    REQUIRE(std::regex_search(closed, m, gapLine));
    CHECK(std::stod(m[1]) == Approx(0.005).epsilon(1e-3));
    CHECK(closed.find("above 1 % of dE") == std::string::npos);
    fs::remove_all(c.parent_path());
}
