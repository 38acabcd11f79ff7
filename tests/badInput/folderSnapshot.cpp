// Snapshots of a folder's files (folderSnapshot.hpp).
#include "folderSnapshot.hpp"

#include <fstream>
#include <sstream>

namespace badInput {

namespace fs = std::filesystem;

Snapshot takeSnapshot(const fs::path& folder)
{
    Snapshot files;
    for (const auto& item : fs::recursive_directory_iterator(folder)) {
        if (!item.is_regular_file()) continue;
        // sphFoam's case lock (libsph/case/caseLock) holds the pid of the last run, not data.
        if (item.path().filename() == ".sphFoam.lock") continue;
        std::ifstream in(item.path(), std::ios::binary);
        std::stringstream bytes;
        bytes << in.rdbuf();
        files[fs::relative(item.path(), folder).string()] = bytes.str();
    }
    return files;
}

std::vector<std::string> changedFiles(const Snapshot& before, const Snapshot& after)
{
    std::vector<std::string> changed;
    for (const auto& [file, bytes] : before) {
        const auto it = after.find(file);
        if (it == after.end())
            changed.push_back(file + " was removed");
        else if (it->second != bytes)
            changed.push_back(file + " was changed");
    }
    return changed;
}

} // namespace badInput
