// What the fault tests check on a case after a kill or a stop: every time folder complete,
// the .pvd naming only complete folders, and the final state against a straight run.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace sphTest {

// One line per problem: a time folder whose particles.h5 does not read completely (every
// dataset and attribute, time matching the folder name), without particles.vtp, or holding
// anything else (a temporary); a .pvd entry naming a file that does not exist.
[[nodiscard]] std::vector<std::string> incompleteTimeFolders(const std::filesystem::path& caseDir);

// The hidden staging folders (".<time>.writing") a killed writer left in the case.
[[nodiscard]] std::vector<std::string> stagingFolders(const std::filesystem::path& caseDir);

// The name of the latest time folder ("" if none).
[[nodiscard]] std::string latestTimeName(const std::filesystem::path& caseDir);

// "" when the two particle files hold the same state bit for bit (time, step, and every
// particle's position, velocity, density, pressure and mass, matched by id); else what differs.
[[nodiscard]] std::string stateDifference(const std::filesystem::path& a, const std::filesystem::path& b);

} // namespace sphTest
