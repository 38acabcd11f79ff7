// sphFoam's log lines (runLog.hpp).
#include "application/runLog.hpp"

#include <algorithm>
#include <cstdio>

namespace sph {

std::string durationText(double seconds)
{
    if (!(seconds < 1e9)) return "--:--:--";   // unknown (no progress yet) or beyond any run
    const auto s = static_cast<long>(std::max(0.0, seconds));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    return buf;
}

RunLog::RunLog(double startTime, std::int64_t startStep, double endTime, double progressInterval,
               std::size_t fluidCount)
    : wallStart_(Clock::now()), lastReport_(wallStart_), startTime_(startTime), endTime_(endTime),
      progressInterval_(progressInterval), startStep_(startStep), fluidCount_(fluidCount)
{
}

double RunLog::wallTime() const { return std::chrono::duration<double>(Clock::now() - wallStart_).count(); }

void RunLog::progress(double time, double dt, std::int64_t step)
{
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - lastReport_).count() < progressInterval_) return;
    lastReport_ = now;
    const double wall = std::chrono::duration<double>(now - wallStart_).count();
    const double rate = static_cast<double>(step - startStep_) / wall;
    const double simRate = (time - startTime_) / wall;
    std::printf("t = %-10.6g dt = %-10.4g step %-8lld %8.1f steps/s %10.4g particle-steps/s  ETA %s\n", time, dt,
                static_cast<long long>(step), rate, rate * static_cast<double>(fluidCount_),
                durationText((endTime_ - time) / std::max(simRate, 1e-300)).c_str());
    std::fflush(stdout);
}

void RunLog::wallGuard(const RunSummary& s)
{
    if (s.guardCorrections > 0)
        std::printf("Wall guard: %lld corrections (fluid particles put back from beyond the first wall layer), kinetic "
                    "energy removed %.4g J, potential energy added %.4g J (energy removed %.4g J = -QN_guard)\n",
                    static_cast<long long>(s.guardCorrections), s.guardKinetic, s.guardPotential,
                    s.guardKinetic - s.guardPotential);
    std::fflush(stdout);
}

void RunLog::end(const RunSummary& s)
{
    if (s.steps > 0) {
        const double steps = static_cast<double>(s.steps);
        std::printf("End: %lld steps in %.2f s wall time (%.1f steps/s, %.4g particle-steps/s, %.3g us per particle per RK stage)\n",
                    static_cast<long long>(s.steps), s.wallTime, steps / s.wallTime,
                    steps * static_cast<double>(s.fluidParticles) / s.wallTime, s.usPerParticleStage());
    } else {
        std::printf("End: 0 steps: the case is already at endTime %g s\n", s.endTime);
    }
    std::fflush(stdout);
}

} // namespace sph
