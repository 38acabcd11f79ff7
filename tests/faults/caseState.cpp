// Checks of time folders and states for the fault tests (caseState.hpp).
#include "caseState.hpp"

#include "case/timeFolders.hpp"
#include "case/timeName.hpp"
#include "io/particleFile.hpp"
#include "runTool.hpp"

#include <algorithm>
#include <map>
#include <regex>

namespace sphTest {

namespace fs = std::filesystem;

std::vector<std::string> incompleteTimeFolders(const fs::path& caseDir)
{
    std::vector<std::string> problems;
    for (const sph::TimeFolder& f : sph::listTimeFolders(caseDir)) {
        try {
            sph::StateInfo info;
            const sph::ParticleSet<2> p = sph::io::readParticleFile<2>(f.path / "particles.h5", info);
            if (sph::timeName(info.time) != f.name)
                problems.push_back(f.name + "/particles.h5 holds time " + sph::timeName(info.time));
            if (p.size() == 0) problems.push_back(f.name + "/particles.h5 holds no particles");
        } catch (const std::exception& e) {
            problems.push_back(f.name + ": " + e.what());
        }
        for (const auto& item : fs::directory_iterator(f.path)) {
            const std::string name = item.path().filename().string();
            if (name != "particles.h5" && name != "particles.vtp")
                problems.push_back(f.name + " holds " + name);
        }
        if (!fs::exists(f.path / "particles.vtp")) problems.push_back(f.name + " has no particles.vtp");
    }
    for (const auto& item : fs::directory_iterator(caseDir)) {
        if (item.path().extension() != ".pvd") continue;
        const std::string pvd = readText(item.path());
        const std::regex entry("file=\"([^\"]+)\"");
        for (auto m = std::sregex_iterator(pvd.begin(), pvd.end(), entry); m != std::sregex_iterator(); ++m)
            if (!fs::exists(caseDir / (*m)[1].str()))
                problems.push_back(item.path().filename().string() + " names " + (*m)[1].str() +
                                   ", which does not exist");
    }
    return problems;
}

std::vector<std::string> stagingFolders(const fs::path& caseDir)
{
    std::vector<std::string> found;
    for (const auto& item : fs::directory_iterator(caseDir)) {
        const std::string name = item.path().filename().string();
        if (item.is_directory() && name.size() > 9 && name[0] == '.' && name.ends_with(".writing"))
            found.push_back(name);
    }
    return found;
}

std::string latestTimeName(const fs::path& caseDir)
{
    const auto folders = sph::listTimeFolders(caseDir);
    return folders.empty() ? std::string() : folders.back().name;
}

std::string stateDifference(const fs::path& a, const fs::path& b)
{
    sph::StateInfo ia, ib;
    const sph::ParticleSet<2> pa = sph::io::readParticleFile<2>(a, ia);
    const sph::ParticleSet<2> pb = sph::io::readParticleFile<2>(b, ib);
    if (ia.time != ib.time || ia.step != ib.step)
        return "time/step " + sph::timeName(ia.time) + "/" + std::to_string(ia.step) + " against " +
               sph::timeName(ib.time) + "/" + std::to_string(ib.step);
    if (pa.size() != pb.size())
        return std::to_string(pa.size()) + " particles against " + std::to_string(pb.size());
    std::map<std::int64_t, std::size_t> rowOfId;
    for (std::size_t i = 0; i < pb.size(); ++i)
        rowOfId[pb.id[i]] = i;
    std::size_t differ = 0;
    double dr = 0.0;
    for (std::size_t i = 0; i < pa.size(); ++i) {
        const auto it = rowOfId.find(pa.id[i]);
        if (it == rowOfId.end()) return "particle id " + std::to_string(pa.id[i]) + " only in " + a.string();
        const std::size_t j = it->second;
        const bool same = pa.position[i] == pb.position[j] && pa.velocity[i] == pb.velocity[j] &&
                          pa.density[i] == pb.density[j] && pa.pressure[i] == pb.pressure[j] &&
                          pa.mass[i] == pb.mass[j];
        if (!same) {
            ++differ;
            dr = std::max(dr, (pa.position[i] - pb.position[j]).norm());
        }
    }
    if (differ == 0) return {};
    return std::to_string(differ) + " particles differ, max |dr| " + std::to_string(dr) + " m";
}

} // namespace sphTest
