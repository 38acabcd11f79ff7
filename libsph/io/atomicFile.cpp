// Atomic file replacement (temporary + rename), shared by the HDF5, .vtp and .pvd writers.
#include "io/atomicFile.hpp"

#include "core/error.hpp"
#include "io/durable.hpp"

#include <cerrno>
#include <charconv>
#include <csignal>
#include <string>
#include <system_error>

#include <unistd.h>

namespace sph::io {

std::filesystem::path temporaryPath(const std::filesystem::path& file)
{
    std::filesystem::path tmp = file;
    tmp += "." + std::to_string(::getpid()) + ".tmp";
    return tmp;
}

namespace {

// Removes "<file>.tmp" (the name of older versions) and every "<file>.<pid>.tmp" whose process
// no longer runs; a temporary of a live process (another utility writing the same file) stays.
void removeStaleTemporaries(const std::filesystem::path& file, const std::filesystem::path& folder)
{
    const std::string base = file.filename().string();
    const std::string legacy = base + ".tmp", prefix = base + ".";
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
        const std::string name = entry.path().filename().string();
        bool stale = name == legacy;
        if (!stale && name.size() > prefix.size() + 4 && name.compare(0, prefix.size(), prefix) == 0 &&
            name.compare(name.size() - 4, 4, ".tmp") == 0) {
            const char* first = name.data() + prefix.size();
            const char* last = name.data() + name.size() - 4;
            long pid = 0;
            const auto [end, parsed] = std::from_chars(first, last, pid);
            // "<file>.<digits>.tmp" only ("<file>.vtp.tmp" is another file's); a live process keeps its own
            stale = parsed == std::errc() && end == last && pid > 0 &&
                    (pid == ::getpid() || (::kill(static_cast<pid_t>(pid), 0) == -1 && errno == ESRCH));
        }
        if (!stale) continue;
        std::error_code ignored;
        std::filesystem::remove(entry.path(), ignored);
    }
}

} // namespace

namespace {

std::filesystem::path folderOf(const std::filesystem::path& file)
{
    const std::filesystem::path folder = file.parent_path().empty() ? "." : file.parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        throw Error(file.string() + ": cannot write, folder " + folder.string() + " does not exist");
    return folder;
}

} // namespace

std::filesystem::path beginAtomicWrite(const std::filesystem::path& file)
{
    removeStaleTemporaries(file, folderOf(file));   // left by a killed run
    return temporaryPath(file);
}

void discardAtomicWrite(const std::filesystem::path& temporary) noexcept
{
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
}

void finishAtomicWrite(const std::filesystem::path& file, const std::filesystem::path& temporary)
{
    const std::filesystem::path folder = folderOf(file);
    try {
        syncFile(temporary);   // the data is on the disk before the name points at it
    } catch (...) {
        discardAtomicWrite(temporary);
        throw;
    }
    std::error_code ec;
    std::filesystem::rename(temporary, file, ec);
    if (ec) {
        discardAtomicWrite(temporary);
        throw Error(file.string() + ": cannot rename " + temporary.string() + " over it: " + ec.message());
    }
    syncFolder(folder);
}

void writeAtomically(const std::filesystem::path& file,
                     const std::function<void(const std::filesystem::path& temporary)>& write)
{
    const std::filesystem::path tmp = beginAtomicWrite(file);
    try {
        write(tmp);
    } catch (const std::filesystem::filesystem_error& e) {
        discardAtomicWrite(tmp);
        throw Error(file.string() + ": cannot write " + tmp.string() + ": " + e.code().message());
    } catch (...) {
        discardAtomicWrite(tmp);
        throw;
    }
    finishAtomicWrite(file, tmp);
}

} // namespace sph::io
