// The energy function object's log as energyBudget reads it: postProcessing/<name>/<t0>/<name>.dat
// (functionObjects/energy.hpp), every start-time folder in time order, joined into one series.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sph::budget {

struct EnergyLog {
    std::vector<std::filesystem::path> files;           // the files read, in time order
    std::vector<std::string> columns;                   // without "time"; those of every segment
    std::vector<std::string> leftOut;                   // columns only some segments have (not read)
    std::vector<double> time;
    std::map<std::string, std::vector<double>> values;  // column -> one value per row

    [[nodiscard]] const std::vector<double>& column(const std::string& name) const;   // throws naming the file
};

// Reads the log of function object `name` in case `root`. A restart writes a new <t0> folder
// whose integrals (W*, Q*) start again from 0: they are offset by the previous segment's value at
// that time, and rows of the earlier segment at or after the restart are dropped. Only the
// columns every segment has are joined (a restart with another sphFoam version may log others).
// Throws sph::Error with the expected path when there is no log or a required column is missing.
[[nodiscard]] EnergyLog readEnergyLog(const std::filesystem::path& root, const std::string& name);

} // namespace sph::budget
