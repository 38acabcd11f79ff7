// Staged folders: fill under a hidden name, publish with one rename (stagedFolder.hpp).
#include "io/stagedFolder.hpp"

#include "core/error.hpp"
#include "io/durable.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <system_error>

namespace sph::io {

namespace fs = std::filesystem;

namespace {

const std::string stagingSuffix = ".writing";
const std::string retiredSuffix = ".old";

fs::path hiddenSibling(const fs::path& folder, const std::string& suffix)
{
    return folder.parent_path() / ("." + folder.filename().string() + suffix);
}

bool endsWith(const std::string& text, const std::string& tail)
{
    return text.size() > tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// "<name>" of ".<name><suffix>", or "" when `hidden` is not of that form.
std::string visibleName(const std::string& hidden, const std::string& suffix)
{
    if (hidden.size() < 2 + suffix.size() || hidden[0] != '.' || !endsWith(hidden, suffix)) return {};
    return hidden.substr(1, hidden.size() - 1 - suffix.size());
}

void removeFolder(const fs::path& folder)
{
    std::error_code ec;
    fs::remove_all(folder, ec);
    if (ec) throw Error("cannot remove folder '" + folder.string() + "': " + ec.message());
}

// Swaps two existing folders in one step; false when the file system does not support it.
bool exchangeFolders(const fs::path& a, const fs::path& b)
{
    if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0) return true;
    const int error = errno;
    if (error == EINVAL || error == ENOSYS || error == ENOTSUP) return false;
    throw Error("cannot replace folder '" + b.string() + "' by '" + a.string() +
                "': " + std::strerror(error));
}

void renameFolder(const fs::path& from, const fs::path& to)
{
    std::error_code ec;
    fs::rename(from, to, ec);
    if (ec)
        throw Error("cannot rename folder '" + from.string() + "' to '" + to.string() + "': " + ec.message());
}

} // namespace

fs::path stagingFolder(const fs::path& folder)
{
    return hiddenSibling(folder, stagingSuffix);
}

fs::path retiredFolder(const fs::path& folder)
{
    return hiddenSibling(folder, retiredSuffix);
}

fs::path beginStagedFolder(const fs::path& folder)
{
    const fs::path staging = stagingFolder(folder);
    removeFolder(staging);
    std::error_code ec;
    fs::create_directory(staging, ec);
    if (ec)
        throw Error("cannot create time folder '" + folder.string() + "' (as " + staging.filename().string() +
                    "): " + ec.message());
    return staging;
}

void publishStagedFolder(const fs::path& staging, const fs::path& folder)
{
    // The files in the staging folder were synced as they were written (atomicFile.hpp); its
    // entries are made durable before the rename publishes it, and the parent's after it.
    syncFolder(staging);
    const fs::path parent = folder.parent_path().empty() ? fs::path(".") : folder.parent_path();
    std::error_code ec;
    if (!fs::exists(folder, ec)) {
        renameFolder(staging, folder);
        syncFolder(parent);
        return;
    }
    if (exchangeFolders(staging, folder)) {
        syncFolder(parent);
        removeFolder(staging); // now holds the old folder
        return;
    }
    // No atomic swap here: retire the old folder first; recoverStagedFolders puts it back if
    // the run is killed before the new one is in place.
    const fs::path retired = retiredFolder(folder);
    removeFolder(retired);
    renameFolder(folder, retired);
    renameFolder(staging, folder);
    syncFolder(parent);
    removeFolder(retired);
}

std::vector<std::string> recoverStagedFolders(const fs::path& parent)
{
    std::vector<std::string> lines;
    std::vector<fs::path> staged, retired;
    std::error_code ec;
    for (const auto& item : fs::directory_iterator(parent, ec)) {
        if (!item.is_directory()) continue;
        const std::string name = item.path().filename().string();
        if (!visibleName(name, stagingSuffix).empty())
            staged.push_back(item.path());
        else if (!visibleName(name, retiredSuffix).empty())
            retired.push_back(item.path());
    }
    if (ec) throw Error("cannot read folder '" + parent.string() + "': " + ec.message());
    for (const fs::path& s : staged) {
        removeFolder(s);
        lines.push_back("removed " + s.filename().string() + ", an unfinished time folder " +
                        visibleName(s.filename().string(), stagingSuffix) + " of an interrupted run");
    }
    for (const fs::path& r : retired) {
        const fs::path folder = parent / visibleName(r.filename().string(), retiredSuffix);
        if (fs::exists(folder, ec)) {
            removeFolder(r);
            continue;
        }
        renameFolder(r, folder);
        lines.push_back("restored time folder " + folder.filename().string() + " from " +
                        r.filename().string() + " (a replacement was interrupted)");
    }
    return lines;
}

} // namespace sph::io
