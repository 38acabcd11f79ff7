// An application of the toolkit as a child process that a test can signal or kill at chosen
// moments: started with posix_spawn, stdout and stderr to files, waited for with waitpid.
#pragma once
#include <chrono>
#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

namespace sphTest {

class ToolProcess {
  public:
    // Starts "<bin>/<tool> arguments..." with stdout to `out` and stderr to `err`.
    ToolProcess(const std::string& tool, const std::vector<std::string>& arguments,
                const std::filesystem::path& out, const std::filesystem::path& err);
    ~ToolProcess(); // kills and reaps a child still running
    ToolProcess(const ToolProcess&) = delete;
    ToolProcess& operator=(const ToolProcess&) = delete;

    void signal(int signal) const;
    // Waits for the end; the exit code, or 128 + signal for a child killed by a signal.
    int wait();
    // True once the child has ended (reaps it).
    bool finished();

  private:
    pid_t pid_ = -1;
    int status_ = 0;
    bool reaped_ = false;
};

// Polls `file` until it contains `text` or `timeout` passes; true when found.
bool waitForText(const std::filesystem::path& file, const std::string& text,
                 std::chrono::milliseconds timeout);

} // namespace sphTest
