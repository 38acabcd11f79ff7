// The sdof motion: a tank of mass M_t on springs (stiffness k, damping c) carrying fluid,
// moving along the vertical; z is measured from the static equilibrium with the fluid at rest.
// The fluid acts on the tank through the walls: with F = sum_i m_i (du_i/dt + a_tank) . up the
// force along up on the fluid from the walls and gravity (zero at rest), Newton's third law gives
//     M_t d2z/dt2 = -k z - c dz/dt - F.
// F is taken from the particles at each RK stage, and z, dz/dt are integrated with the solver's
// RK4 stages (docs/theory.md, "Spring-mounted tank"). The fluid's inertia reaches the tank
// through the pressure field (a compressible column: an acoustic spring between tank and water).
#pragma once
#include "physics/tankMotion.hpp"

#include <array>

namespace sph {

class SpringMountedTank final : public TankMotion {
public:
    struct Parameters {
        double tankMass = 0.0, stiffness = 0.0, damping = 0.0;
    };

    // fluidForce: F at the start state (0 for water at rest), for the first wall filling.
    SpringMountedTank(const Parameters& p, double displacement, double velocity, double fluidForce = 0.0);

    [[nodiscard]] double wallFillAcceleration(double) const override { return lastAcceleration_; }
    TankKinematics stage(int s, double t, double dt, double fluidForce) override;
    void accept(double dt) override;
    [[nodiscard]] TankKinematics current(double t) const override;
    [[nodiscard]] bool hasState() const override { return true; }

    // d2z/dt2 for a state and the fluid force F.
    [[nodiscard]] double acceleration(double z, double w, double fluidForce) const;

private:
    Parameters p_;
    double z_, w_;              // accepted state
    double lastForce_ = 0.0;          // F of the latest stage
    double lastAcceleration_ = 0.0;   // d2z/dt2 of the latest stage or accepted state (the next wall filling's)
    std::array<double, 4> kz_{}, kw_{};   // stage slopes of the step under way
};

} // namespace sph
