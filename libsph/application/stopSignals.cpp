// Stop requests by SIGINT / SIGTERM / SIGHUP / SIGPIPE (stopSignals.hpp).
#include "application/stopSignals.hpp"

#include <algorithm>
#include <cstring>
#include <iterator>
#include <unistd.h>

namespace sph {

namespace {

volatile std::sig_atomic_t caughtSignal = 0;

// Written once, before the handlers are installed; read by the handler only.
char secondSignalLine[160] = {};
std::size_t secondSignalLength = 0;

// The signals handled, in the order of StopSignals::previous_.
constexpr int stopSignalNumbers[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};

extern "C" void onStopSignal(int signal)
{
    // Once stdout's reader is gone every further write to it raises SIGPIPE again: those
    // repeats are not a second request to stop.
    if (signal == SIGPIPE && caughtSignal != 0) return;
    if (caughtSignal != 0) {
        // Only async-signal-safe calls here: write(2) and _exit(2).
        if (secondSignalLength > 0) {
            const ssize_t ignored = ::write(STDERR_FILENO, secondSignalLine, secondSignalLength);
            (void)ignored;
        }
        ::_exit(128 + signal);
    }
    caughtSignal = signal;
}

} // namespace

StopSignals::StopSignals(const std::string& application)
{
    const std::string line = application +
                             ": second stop signal: exiting now (every time folder on disk is complete; "
                             "startFrom latestTime continues from the last one)\n";
    secondSignalLength = std::min(line.size(), sizeof secondSignalLine);
    std::memcpy(secondSignalLine, line.data(), secondSignalLength);
    caughtSignal = 0;

    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART; // file writes in progress go on rather than fail with EINTR
    for (std::size_t k = 0; k < std::size(stopSignalNumbers); ++k)
        sigaction(stopSignalNumbers[k], &action, &previous_[k]);
}

StopSignals::~StopSignals()
{
    for (std::size_t k = 0; k < std::size(stopSignalNumbers); ++k)
        sigaction(stopSignalNumbers[k], &previous_[k], nullptr);
}

int StopSignals::caught()
{
    return caughtSignal;
}

std::string signalName(int signal)
{
    switch (signal) {
    case SIGINT:
        return "SIGINT";
    case SIGTERM:
        return "SIGTERM";
    case SIGHUP:
        return "SIGHUP";
    case SIGPIPE:
        return "SIGPIPE";
    default:
        return "signal " + std::to_string(signal);
    }
}

} // namespace sph
