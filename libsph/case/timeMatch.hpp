// The one rule by which two times are the same, or a time has reached another: within a
// relative 1e-9 (of the larger time, or of the interval for schedules), far above the
// round-off of a time accumulated over millions of steps and far below any time step.
// Time folders found by -time and startTime, the write schedule and the function objects'
// sampling all use it.
#pragma once
#include <algorithm>
#include <cmath>

namespace sph {

inline constexpr double timeTolerance = 1e-9;

// a and b stand for the same time (neither may be NaN or infinite).
[[nodiscard]] inline bool sameTime(double a, double b)
{
    if (!std::isfinite(a) || !std::isfinite(b)) return false;
    return std::abs(a - b) <= timeTolerance * std::max({1e-300, std::abs(a), std::abs(b)});
}

// t has reached `target` of a schedule of step `interval`.
[[nodiscard]] inline bool reached(double t, double target, double interval)
{
    return t >= target - timeTolerance * interval;
}

// The first multiple of `interval` after t, a time within the tolerance of a multiple counting as on it.
[[nodiscard]] inline double nextMultiple(double t, double interval)
{
    return (std::floor(t / interval + timeTolerance) + 1.0) * interval;
}

} // namespace sph
