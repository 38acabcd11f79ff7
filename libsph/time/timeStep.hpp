// The time-step limits of docs/theory.md "Time stepping": acoustic CFL h/(c0 + Umax), viscous
// 0.125 h^2/nu, body force 0.25 sqrt(h/|a|max), and the model's explicit numerical diffusion
// 0.9 * 2.785 / rate (RK4's real-axis limit with a 10 % margin; time/diffusionStability.hpp).
#pragma once
#include "time/rungeKutta4.hpp"

#include <cmath>
#include <limits>

namespace sph {

struct TimeStepLimits {
    double cfl = 1.0;
    double h = 0.0;
    double c0 = 0.0;
    double nu = 0.0;   // kinematic viscosity (+ max eddy viscosity when present)
    double diffusionRate = 0.0;   // largest decay rate of the model's numerical diffusion [1/s], 0: none
};

// The margin below RK4's real-axis limit that the diffusion limit keeps.
inline constexpr double diffusionSafety = 0.9;

// The longest step RK4 takes stably with a diffusion whose fastest mode decays at rate [1/s].
[[nodiscard]] inline double diffusionTimeStep(double rate)
{
    return rate > 0.0 ? diffusionSafety * rk4::realStabilityLimit / rate : std::numeric_limits<double>::infinity();
}

// The stable step and the limit that set it (the shortest of the four).
struct LimitedTimeStep {
    double dt = std::numeric_limits<double>::infinity();
    const char* limit = "acoustic";   // "acoustic", "viscous", "body force", "diffusion"
};

[[nodiscard]] inline LimitedTimeStep limitedTimeStep(const TimeStepLimits& l, double uMax, double aMax)
{
    constexpr double inf = std::numeric_limits<double>::infinity();
    const LimitedTimeStep candidates[] = {
        {l.cfl * l.h / (l.c0 + uMax), "acoustic"},
        {l.nu > 0.0 ? 0.125 * l.h * l.h / l.nu : inf, "viscous"},
        {aMax > 0.0 ? 0.25 * std::sqrt(l.h / aMax) : inf, "body force"},
        {diffusionTimeStep(l.diffusionRate), "diffusion"},
    };
    LimitedTimeStep best = candidates[0];
    for (const LimitedTimeStep& c : candidates)
        if (c.dt < best.dt) best = c;
    return best;
}

[[nodiscard]] inline double stableTimeStep(const TimeStepLimits& l, double uMax, double aMax)
{
    return limitedTimeStep(l, uMax, aMax).dt;
}

// The shortest stable step a run accepts, as a fraction of endTime (docs/robustness.md): a
// shorter one would need more than 1e12 steps.
inline constexpr double shortestStepFraction = 1e-12;

} // namespace sph
