// fsync of files and folders (durable.hpp).
#include "io/durable.hpp"

#include "core/error.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace sph::io {

namespace {

void sync(const std::filesystem::path& path, int flags, const char* what)
{
    const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
    if (fd < 0) throw Error(path.string() + ": cannot open the " + what + " to sync it: " + std::strerror(errno));
    const int result = ::fsync(fd);
    const int error = errno;
    ::close(fd);
    // A folder on a file system that cannot sync folders (EINVAL) has nothing more to make durable.
    if (result != 0 && !(error == EINVAL && (flags & O_DIRECTORY)))
        throw Error(path.string() + ": cannot write the " + what + " to the disk: " + std::strerror(error));
}

} // namespace

void syncFile(const std::filesystem::path& file) { sync(file, O_RDONLY, "file"); }

void syncFolder(const std::filesystem::path& folder)
{
    sync(folder.empty() ? std::filesystem::path(".") : folder, O_RDONLY | O_DIRECTORY, "folder");
}

} // namespace sph::io
