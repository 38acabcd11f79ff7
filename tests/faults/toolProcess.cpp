// ToolProcess: spawning, signalling and reaping an application (toolProcess.hpp).
#include "toolProcess.hpp"

#include "runTool.hpp"

#include <cerrno>
#include <csignal>
#include <fcntl.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>

extern char** environ;

namespace sphTest {

ToolProcess::ToolProcess(const std::string& tool, const std::vector<std::string>& arguments,
                         const std::filesystem::path& out, const std::filesystem::path& err)
{
    const std::string program = std::string(SPH_BIN_DIR) + "/" + tool;
    std::vector<std::string> words{program};
    words.insert(words.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& w : words)
        argv.push_back(w.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int rc = posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw std::runtime_error("cannot start " + program);
}

ToolProcess::~ToolProcess()
{
    if (reaped_ || pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    (void)wait();
}

void ToolProcess::signal(int signal) const
{
    if (!reaped_) ::kill(pid_, signal);
}

int ToolProcess::wait()
{
    while (!reaped_) {
        if (::waitpid(pid_, &status_, 0) == pid_)
            reaped_ = true;
        else if (errno != EINTR)
            throw std::runtime_error("waitpid failed");
    }
    if (WIFEXITED(status_)) return WEXITSTATUS(status_);
    return WIFSIGNALED(status_) ? 128 + WTERMSIG(status_) : -1;
}

bool ToolProcess::finished()
{
    if (reaped_) return true;
    if (::waitpid(pid_, &status_, WNOHANG) == pid_) reaped_ = true;
    return reaped_;
}

bool waitForText(const std::filesystem::path& file, const std::string& text,
                 std::chrono::milliseconds timeout)
{
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
        if (readText(file).find(text) != std::string::npos) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return false;
}

} // namespace sphTest
