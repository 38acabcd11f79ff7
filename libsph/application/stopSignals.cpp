// Stop requests by SIGINT / SIGTERM (stopSignals.hpp).
#include "application/stopSignals.hpp"

#include <algorithm>
#include <cstring>
#include <unistd.h>

namespace sph {

namespace {

volatile std::sig_atomic_t caughtSignal = 0;

// Written once, before the handlers are installed; read by the handler only.
char secondSignalLine[160] = {};
std::size_t secondSignalLength = 0;

extern "C" void onStopSignal(int signal)
{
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
    sigaction(SIGINT, &action, &previousInt_);
    sigaction(SIGTERM, &action, &previousTerm_);
}

StopSignals::~StopSignals()
{
    sigaction(SIGINT, &previousInt_, nullptr);
    sigaction(SIGTERM, &previousTerm_, nullptr);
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
    default:
        return "signal " + std::to_string(signal);
    }
}

} // namespace sph
