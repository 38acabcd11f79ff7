// RK4 stages of the spring-mounted tank (springMountedTank.hpp).
#include "physics/springMountedTank.hpp"

#include "core/error.hpp"
#include "time/rungeKutta4.hpp"

namespace sph {

SpringMountedTank::SpringMountedTank(const Parameters& p, double displacement, double velocity, double fluidForce)
    : p_(p), z_(displacement), w_(velocity), lastForce_(fluidForce)
{
    if (!(p_.tankMass > 0.0)) throw Error("constant/motionProperties: sdof needs a positive tank 'mass'");
    if (p_.stiffness < 0.0 || p_.damping < 0.0)
        throw Error("constant/motionProperties: sdof 'stiffness' and 'damping' must be non-negative");
    lastAcceleration_ = acceleration(z_, w_, lastForce_);
}

double SpringMountedTank::acceleration(double z, double w, double fluidForce) const
{
    return (-p_.stiffness * z - p_.damping * w - fluidForce) / p_.tankMass;
}

TankKinematics SpringMountedTank::stage(int s, double, double dt, double fluidForce)
{
    // Stage state y_s = y_0 + a_(s-1) dt k_(s-1) (classical RK4), slope k_s = (w_s, a(y_s)).
    const double a = s == 0 ? 0.0 : rk4::a[s - 1] * dt;
    const double z = s == 0 ? z_ : z_ + a * kz_[s - 1];
    const double w = s == 0 ? w_ : w_ + a * kw_[s - 1];
    lastForce_ = fluidForce;
    lastAcceleration_ = acceleration(z, w, fluidForce);
    kz_[s] = w;
    kw_[s] = lastAcceleration_;
    return {z, w, lastAcceleration_};
}

void SpringMountedTank::accept(double dt)
{
    double dz = 0.0, dw = 0.0;
    for (int s = 0; s < 4; ++s) {
        dz += rk4::b[s] * kz_[s];
        dw += rk4::b[s] * kw_[s];
    }
    z_ += dt * dz;
    w_ += dt * dw;
    // The next step's first wall filling takes the accepted state (as a restart from it does).
    lastAcceleration_ = acceleration(z_, w_, lastForce_);
}

TankKinematics SpringMountedTank::current(double) const
{
    return {z_, w_, acceleration(z_, w_, lastForce_)};
}

} // namespace sph
