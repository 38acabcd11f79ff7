// One writer per time folder among the post-processing utilities: vorticityField and
// freeSurfaceExtract each hold an exclusive flock(2) on the folder itself while they read a time,
// add their fields to its particles.h5 and rewrite its .vtp, so two utilities run on one case at
// once add both their fields instead of one losing the other's. A second utility waits for the
// first; the kernel drops the lock when its holder ends in any way.
#pragma once
#include <filesystem>

namespace sph {

class TimeFolderLock {
public:
    // Waits for the lock; throws sph::Error naming the folder when it cannot be opened or locked.
    explicit TimeFolderLock(const std::filesystem::path& folder);
    ~TimeFolderLock();
    TimeFolderLock(const TimeFolderLock&) = delete;
    TimeFolderLock& operator=(const TimeFolderLock&) = delete;

private:
    int fd_ = -1;
};

} // namespace sph
