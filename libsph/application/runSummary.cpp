// The run summary of sphFoam (runSummary.hpp).
#include "application/runSummary.hpp"

#include "case/timeName.hpp"
#include "core/error.hpp"
#include "io/atomicFile.hpp"

#include "sph/version.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace sph {

namespace {

std::string number(double v)
{
    if (!std::isfinite(v)) return "null";
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, end);
}

std::string quoted(const std::string& s)
{
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) < 0x20) continue;
        out += c;
    }
    return out + "\"";
}

} // namespace

double RunSummary::usPerParticleStage() const
{
    return wallTime * 1e6 / (4.0 * static_cast<double>(steps) * static_cast<double>(fluidParticles));
}

std::filesystem::path runSummaryPath(const CaseDirectory& caseDir, double startTime)
{
    return caseDir.root() / "postProcessing" / "solverPerformance" / timeName(startTime) / "runSummary.json";
}

void writeRunSummary(const CaseDirectory& caseDir, const RunSummary& s)
{
    const double steps = static_cast<double>(s.steps);
    const bool ran = s.steps > 0 && s.wallTime > 0.0;
    std::ostringstream os;
    os << "{\n"
       << "  \"application\": \"sphFoam\",\n"
       << "  \"version\": " << quoted(toolkitVersion) << ",\n"
       << "  \"model\": " << quoted(s.model) << ",\n"
       << "  \"dimension\": " << s.dimension << ",\n"
       << "  \"fluidParticles\": " << s.fluidParticles << ",\n"
       << "  \"wallParticles\": " << s.wallParticles << ",\n"
       << "  \"threads\": " << s.threads << ",\n"
       << "  \"ranks\": " << s.ranks << ",\n"
       << "  \"status\": " << quoted(s.status) << ",\n"
       << "  \"signal\": " << s.signal << ",\n"
       << "  \"startTime\": " << number(s.startTime) << ",\n"
       << "  \"startStep\": " << s.startStep << ",\n"
       << "  \"endTime\": " << number(s.endTime) << ",\n"
       << "  \"time\": " << number(s.time) << ",\n"
       << "  \"step\": " << s.step << ",\n"
       << "  \"steps\": " << s.steps << ",\n"
       << "  \"wallTime\": " << number(s.wallTime) << ",\n"
       << "  \"writes\": " << s.writes << ",\n"
       << "  \"writeTime\": " << number(s.writeTime) << ",\n"
       << "  \"stepsPerSecond\": " << (ran ? number(steps / s.wallTime) : "null") << ",\n"
       << "  \"particleStepsPerSecond\": "
       << (ran ? number(steps * static_cast<double>(s.fluidParticles) / s.wallTime) : "null") << ",\n"
       << "  \"usPerParticlePerStage\": " << (ran ? number(s.usPerParticleStage()) : "null") << ",\n"
       << "  \"guardCorrections\": " << s.guardCorrections << ",\n"
       << "  \"guardEnergy\": " << number(s.guardKinetic - s.guardPotential) << ",\n"
       << "  \"lastTimeFolder\": " << quoted(s.lastTimeFolder) << "\n"
       << "}\n";
    const std::filesystem::path file = runSummaryPath(caseDir, s.startTime);
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) throw Error(file.parent_path().string() + ": cannot create the folder: " + ec.message());
    io::writeAtomically(file, [&](const std::filesystem::path& tmp) {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << os.str();
        out.close();
        if (!out) throw Error(file.string() + ": cannot write the run summary");
    });
}

} // namespace sph
