// One solver per case: sphFoam holds an exclusive flock(2) on <case>/.sphFoam.lock for its whole
// run, with its pid written in the file. The kernel drops the lock when the process ends in any
// way (SIGKILL included), so a stale file never blocks a restart.
#pragma once
#include <filesystem>
#include <string>

namespace sph {

class CaseLock {
public:
    // Takes the lock; throws sph::Error naming the case and the holder's pid when another process
    // holds it. A case directory where the lock file cannot be created (read-only) is not locked:
    // the run then fails on its first write with that error.
    CaseLock(const std::filesystem::path& caseRoot, const std::string& application);
    ~CaseLock();
    CaseLock(const CaseLock&) = delete;
    CaseLock& operator=(const CaseLock&) = delete;

    [[nodiscard]] static std::filesystem::path file(const std::filesystem::path& caseRoot);

private:
    int fd_ = -1;
};

} // namespace sph
