// The energy budget of one case (case-format.md "energyBudget"): the contract's columns from the
// energy log and dE, the summary table (fractions at the end and per heave period), the .dat file.
#pragma once
#include "energyLog.hpp"
#include "referenceEnergy.hpp"

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace sph::budget {

// The contract's columns, in order (after "time").
[[nodiscard]] const std::vector<std::string>& budgetColumns();

struct Budget {
    std::vector<double> time;
    std::vector<std::vector<double>> rows;   // one per time, budgetColumns() order
    double dE = 0.0;
    std::optional<double> qomegaWall;        // the log's Qomega_wall at the last time; none in older logs
    std::optional<double> qvEddy, qomegaEddy;   // QV_eddy (with LES), Qomega_eddy at the last time
    std::vector<std::string> leftOut;        // log columns not in every restart segment (EnergyLog)

    [[nodiscard]] double value(std::size_t row, const std::string& column) const;
};

// EK EP EC WNF QV Qomega from the log; EFS = QV - Qomega; QN = the explicit numerical
// dissipation; QNresidual = [EK+EP+EC](t) - [EK+EP+EC](t0) - WNF - QV (EC included: the elastic
// energy is where impacts put the mechanical energy the diffusive terms then dissipate);
// EK/dE, EP/dE = changes from t0 over dE; Qtotal = QV + QN. Qomega_wall (the part of Qomega
// next to walls) at the last time is kept when the log has it, for the summary.
[[nodiscard]] Budget computeBudget(const EnergyLog& log, double dE);

// postProcessing/energyBudget/<t0>/energyBudget.dat; returns its path.
std::filesystem::path writeBudget(const std::filesystem::path& caseRoot, const Budget& b, const ReferenceEnergy& ref);

// The summary: dE and its inputs, the dissipated fractions at the end, a table per heave period.
void printSummary(std::ostream& os, const std::string& caseName, const Budget& b, const ReferenceEnergy& ref);

// Runs etc/plot/energyBudget.py with etc/python (etc: $SPH_ETC, else share/sphFoam/etc beside
// the executable's bin) when matplotlib is available; otherwise prints why it skipped. Returns true when a PNG was written.
bool plot(std::ostream& os, const std::vector<std::string>& arguments, const std::filesystem::path& png);

} // namespace sph::budget
