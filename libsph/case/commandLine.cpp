// Boost.ProgramOptions set-up shared by all applications.
#include "case/commandLine.hpp"

#include "core/error.hpp"

#include <iostream>

namespace sph {

namespace po = boost::program_options;

CommandLine::CommandLine(std::string application, std::string description, Features features)
    : application_(std::move(application)), description_(std::move(description)), features_(features),
      specific_("Options of " + application_)
{
}

bool CommandLine::parse(int argc, const char* const argv[])
{
    po::options_description common("Common options");
    common.add_options()
        ("case", po::value<std::string>()->value_name("DIR"), "case directory (default: the current directory)")
        ("set", po::value<std::vector<std::string>>()->composing()->value_name("KEY=VALUE"),
         "override a dictionary entry for this run, e.g. -set endTime=0.2 or -set les.Cs=0.1 (repeatable)")
        ("help", "print this help and exit");
    if (features_.timeSelection) {
        common.add_options()
            ("time", po::value<std::string>()->value_name("RANGES"),
             "act on these time folders only, e.g. 0.1:0.5,0.7 or :0.2")
            ("latestTime", "act on the latest time folder only");
    }
    if (features_.noVTK) common.add_options()("noVTK", "do not write the ParaView .vtp/.pvd files");
    if (features_.parallel)
        common.add_options()("parallel", "run on the ranks of mpirun (MPI): mpirun -np N sphFoam -parallel");

    po::options_description all;
    all.add(common);
    if (!specific_.options().empty()) all.add(specific_);

    const int style = (po::command_line_style::default_style & ~po::command_line_style::allow_guessing) |
                      po::command_line_style::allow_long_disguise;
    try {
        po::store(po::command_line_parser(argc, argv).options(all).positional(positional_).style(style).run(),
                  values_);
        po::notify(values_);
    } catch (const po::error& e) {
        throw Error(std::string(e.what()) + " (see " + application_ + " -help)");
    }

    if (values_.count("help")) {
        std::cout << "Usage: " << application_ << " [OPTIONS]\n\n" << description_ << "\n\n" << all << '\n';
        return false;
    }
    if (values_.count("case")) caseDir_ = values_["case"].as<std::string>();
    if (values_.count("set")) overrides_ = values_["set"].as<std::vector<std::string>>();
    if (features_.timeSelection) {
        latestTime_ = values_.count("latestTime") > 0;
        if (values_.count("time")) {
            if (latestTime_) throw Error("-time and -latestTime exclude each other");
            timeSelection_ = TimeSelection::parse(values_["time"].as<std::string>());
        }
    }
    noVTK_ = features_.noVTK && values_.count("noVTK") > 0;
    parallel_ = features_.parallel && values_.count("parallel") > 0;
    if (!std::filesystem::is_directory(caseDir_))
        throw Error("case directory '" + caseDir_.string() + "' does not exist");
    return true;
}

std::vector<TimeFolder> CommandLine::selectedTimes() const
{
    return selectTimeFolders(caseDir_, timeSelection_, latestTime_);
}

} // namespace sph
