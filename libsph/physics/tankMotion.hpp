// Tank motion laws (constant/motionProperties): the tank moves along the vertical (against
// gravity); the tank-frame solver subtracts its acceleration from g. The solver asks for the
// kinematics at every RK stage, so a motion coupled to the fluid (sdof) is integrated with the
// same stages as the particles; prescribed motions (heave, table) are functions of time only.
#pragma once
#include "physics/motionSettings.hpp"

#include <filesystem>
#include <memory>
#include <vector>

namespace sph {

struct TankKinematics {
    double displacement = 0.0;   // z [m], along up (-g direction)
    double velocity = 0.0;       // dz/dt [m/s]
    double acceleration = 0.0;   // d2z/dt2 [m/s^2]
};

class TankMotion {
public:
    virtual ~TankMotion() = default;
    // The acceleration the wall filling of RK stage s at time t uses (before the stage's fluid
    // force is known): the law's for a prescribed motion, the latest stage's for a coupled one.
    [[nodiscard]] virtual double wallFillAcceleration(double t) const { return current(t).acceleration; }
    // The kinematics at RK stage s (0..3, at time t) of the step of length dt. fluidForce is the
    // force along up on the fluid from the walls and gravity at this stage (sum m (du/dt + a_tank) . up,
    // i.e. the model's rates without the inertial force); only a coupled motion uses it.
    virtual TankKinematics stage(int s, double t, double dt, double fluidForce) = 0;
    // The step is accepted: the stages are combined (a rejected step changes nothing: the
    // accepted state moves only here).
    virtual void accept(double /*dt*/) {}
    // The kinematics at time t of the current (accepted) state.
    [[nodiscard]] virtual TankKinematics current(double t) const = 0;
    // A motion with a state of its own (sdof) stores it in the time folders for restarts.
    [[nodiscard]] virtual bool hasState() const { return false; }
};

// z(t) = A exp(-decay t) cos(2 pi f t).
struct HeaveMotion {
    double amplitude = 0.0, omega = 0.0, decay = 0.0;

    [[nodiscard]] double displacement(double t) const;
    [[nodiscard]] double velocity(double t) const;
    [[nodiscard]] double acceleration(double t) const;
};

[[nodiscard]] HeaveMotion heaveMotion(const MotionSettings& m);

// A motion given as a function of time (heave, table).
template <class Law> class PrescribedMotion final : public TankMotion {
public:
    explicit PrescribedMotion(Law law) : law_(std::move(law)) {}
    TankKinematics stage(int, double t, double, double) override { return current(t); }
    [[nodiscard]] TankKinematics current(double t) const override
    {
        return {law_.displacement(t), law_.velocity(t), law_.acceleration(t)};
    }

private:
    Law law_;
};

// The motion of constant/motionProperties; none gives nullptr. The table file is read relative
// to caseRoot. restart, when not null, is the sdof state (z, dz/dt) stored with the start time,
// and fluidForce the fluid force F stored with it (0 at rest).
[[nodiscard]] std::unique_ptr<TankMotion> makeTankMotion(const MotionSettings& m, const std::filesystem::path& caseRoot,
                                                         const TankKinematics* restart, double fluidForce = 0.0);

} // namespace sph
