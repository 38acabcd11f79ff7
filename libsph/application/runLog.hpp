// What sphFoam prints (log.sphFoam): the start lines, a progress line every progressInterval
// of wall time, the wall guard's line, and "End:" last, as in OpenFOAM.
#pragma once
#include "application/runSummary.hpp"

#include <chrono>
#include <cstdint>
#include <string>

namespace sph {

// hh:mm:ss of a duration (negative: 00:00:00); "--:--:--" when it is unknown (not finite, as the
// ETA before any progress) or longer than 1e9 s.
[[nodiscard]] std::string durationText(double seconds);

class RunLog {
public:
    using Clock = std::chrono::steady_clock;

    RunLog(double startTime, std::int64_t startStep, double endTime, double progressInterval, std::size_t fluidCount);

    // A progress line when progressInterval of wall time has passed since the last one.
    void progress(double time, double dt, std::int64_t step);
    [[nodiscard]] double wallTime() const;
    [[nodiscard]] std::int64_t steps(std::int64_t step) const { return step - startStep_; }

    // "Wall guard: ..." (nothing when it never acted).
    static void wallGuard(const RunSummary& summary);
    // The last line of a finished run: "End: N steps in T s wall time (...)".
    static void end(const RunSummary& summary);

private:
    Clock::time_point wallStart_, lastReport_;
    double startTime_, endTime_, progressInterval_;
    std::int64_t startStep_;
    std::size_t fluidCount_;
};

} // namespace sph
