// SIGINT, SIGTERM, SIGHUP (the terminal or ssh session closed) and SIGPIPE (stdout's reader
// gone, as in `sphFoam | head`) as a request to stop: while a StopSignals object lives, the
// first of them only sets a flag (a volatile sig_atomic_t, async-signal-safe) that the run checks at
// step boundaries, so it can write the current state as a time folder and exit 128 + signal.
// A second one exits at once with 128 + signal: time folders are published by a single
// rename (io/stagedFolder.hpp), so whatever is on disk is complete. A repeated SIGPIPE is not a
// second signal (each write to the closed pipe raises it again).
#pragma once
#include <csignal>
#include <string>

namespace sph {

class StopSignals {
  public:
    // `application` starts the line printed on the second signal.
    explicit StopSignals(const std::string& application);
    ~StopSignals(); // restores the previous handlers
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

    // The first signal caught (SIGINT, SIGTERM, SIGHUP, SIGPIPE), 0 if none.
    [[nodiscard]] static int caught();

  private:
    struct sigaction previous_[4] {}; // SIGINT, SIGTERM, SIGHUP, SIGPIPE
};

// "SIGINT", "SIGTERM", ... ("signal N" for others).
[[nodiscard]] std::string signalName(int signal);

} // namespace sph
