#include "case/timeFolderLock.hpp"

#include "core/error.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/file.h>
#include <unistd.h>

namespace sph {

TimeFolderLock::TimeFolderLock(const std::filesystem::path& folder)
{
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) throw Error(folder.string() + ": cannot open the time folder: " + std::strerror(errno));
    while (::flock(fd, LOCK_EX) != 0) {
        if (errno == EINTR) continue;   // a signal while waiting: wait again
        const int error = errno;
        ::close(fd);
        throw Error(folder.string() + ": cannot lock the time folder: " + std::strerror(error));
    }
    fd_ = fd;
}

TimeFolderLock::~TimeFolderLock()
{
    if (fd_ >= 0) ::close(fd_);   // closing drops the flock
}

} // namespace sph
