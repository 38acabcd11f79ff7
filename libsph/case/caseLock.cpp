#include "case/caseLock.hpp"

#include "core/error.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/file.h>
#include <unistd.h>

namespace sph {

namespace {

// The pid the holder wrote ("" if the file is empty or unreadable).
std::string holderPid(int fd)
{
    char buffer[32] = {};
    const ssize_t n = pread(fd, buffer, sizeof(buffer) - 1, 0);
    if (n <= 0) return "";
    std::string pid(buffer, static_cast<std::size_t>(n));
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    return pid;
}

} // namespace

std::filesystem::path CaseLock::file(const std::filesystem::path& caseRoot) { return caseRoot / ".sphFoam.lock"; }

CaseLock::CaseLock(const std::filesystem::path& caseRoot, const std::string& application)
{
    const std::filesystem::path path = file(caseRoot);
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) return;   // read-only case: nothing to protect here, the first write reports it
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        const std::string pid = holderPid(fd);
        ::close(fd);
        if (error == EWOULDBLOCK)
            throw Error(caseRoot.string() + ": another " + application + (pid.empty() ? "" : " (pid " + pid + ")") +
                        " is running on this case (" + path.filename().string() +
                        "); wait for it to end or stop it (Ctrl-C writes its state) before starting again");
        throw Error(path.string() + ": cannot lock: " + std::strerror(error));
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd, 0) == 0) {
        [[maybe_unused]] const ssize_t written = ::pwrite(fd, pid.data(), pid.size(), 0);
    }
    fd_ = fd;
}

CaseLock::~CaseLock()
{
    if (fd_ >= 0) ::close(fd_);   // closing drops the flock
}

} // namespace sph
