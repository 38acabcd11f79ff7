// The command line common to every application (case-format.md, "Command line"):
// -case, -help, -time, -latestTime, -set key=value, -noVTK; double-dash spellings too,
// option guessing off. Applications add their own options before parse().
#pragma once
#include "case/timeFolders.hpp"

#include <boost/program_options.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace sph {

class CommandLine {
public:
    struct Features {
        bool timeSelection = false;  // -time, -latestTime
        bool noVTK = false;          // -noVTK
        bool parallel = false;       // -parallel (sphFoam under mpirun)
    };

    CommandLine(std::string application, std::string description, Features features);

    // Application-specific options, added before parse().
    boost::program_options::options_description& options() { return specific_; }
    // Positional arguments (for example energyBudget's cases after -compare).
    boost::program_options::positional_options_description& positional() { return positional_; }

    // Parses argv; returns false when -help was printed (the application exits 0).
    // Throws sph::Error naming the application on an unknown or malformed option.
    bool parse(int argc, const char* const argv[]);

    [[nodiscard]] const std::string& application() const { return application_; }
    [[nodiscard]] const std::filesystem::path& caseDir() const { return caseDir_; }
    [[nodiscard]] const TimeSelection& timeSelection() const { return timeSelection_; }
    [[nodiscard]] bool latestTime() const { return latestTime_; }
    [[nodiscard]] bool noVTK() const { return noVTK_; }
    [[nodiscard]] bool parallel() const { return parallel_; }
    [[nodiscard]] const std::vector<std::string>& overrides() const { return overrides_; }
    [[nodiscard]] const boost::program_options::variables_map& values() const { return values_; }

    // The time folders chosen by -time / -latestTime (all of them without either).
    [[nodiscard]] std::vector<TimeFolder> selectedTimes() const;

private:
    std::string application_;
    std::string description_;
    Features features_;
    boost::program_options::options_description specific_;
    boost::program_options::positional_options_description positional_;
    boost::program_options::variables_map values_;
    std::filesystem::path caseDir_ = ".";
    TimeSelection timeSelection_;
    bool latestTime_ = false;
    bool noVTK_ = false;
    bool parallel_ = false;
    std::vector<std::string> overrides_;
};

} // namespace sph
