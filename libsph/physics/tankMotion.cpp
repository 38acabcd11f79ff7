// Derivatives of the heave law z = A e^{-l t} cos(w t), and the motion factory.
#include "physics/tankMotion.hpp"

#include "core/error.hpp"
#include "physics/motionTable.hpp"
#include "physics/springMountedTank.hpp"

#include <cmath>
#include <numbers>

namespace sph {

double HeaveMotion::displacement(double t) const
{
    return amplitude * std::exp(-decay * t) * std::cos(omega * t);
}

double HeaveMotion::velocity(double t) const
{
    const double e = amplitude * std::exp(-decay * t);
    return -e * (decay * std::cos(omega * t) + omega * std::sin(omega * t));
}

double HeaveMotion::acceleration(double t) const
{
    const double e = amplitude * std::exp(-decay * t);
    return e * ((decay * decay - omega * omega) * std::cos(omega * t) + 2.0 * decay * omega * std::sin(omega * t));
}

HeaveMotion heaveMotion(const MotionSettings& m)
{
    return HeaveMotion{m.amplitude, 2.0 * std::numbers::pi * m.frequency, m.decay};
}

std::unique_ptr<TankMotion> makeTankMotion(const MotionSettings& m, const std::filesystem::path& caseRoot,
                                           const TankKinematics* restart, double fluidForce)
{
    if (m.type == "none") return nullptr;
    if (m.type == "heave") return std::make_unique<PrescribedMotion<HeaveMotion>>(heaveMotion(m));
    if (m.type == "table") {
        const std::filesystem::path file = std::filesystem::path(m.tableFile).is_absolute()
                                               ? std::filesystem::path(m.tableFile)
                                               : caseRoot / m.tableFile;
        return std::make_unique<PrescribedMotion<MotionTable>>(readMotionTable(file));
    }
    if (m.type == "sdof") {
        SpringMountedTank::Parameters p{m.mass, m.stiffness, m.damping};
        TankKinematics start{m.initialDisplacement, 0.0, 0.0};
        if (restart) start = *restart;
        return std::make_unique<SpringMountedTank>(p, start.displacement, start.velocity, fluidForce);
    }
    throw Error("constant/motionProperties: motion type '" + m.type + "' is not available");
}

} // namespace sph
