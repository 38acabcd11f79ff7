// constant/physicalProperties: density, viscosity, gravity and sound speed of the fluid (SI).
#pragma once
#include "core/vec.hpp"
#include "dictionary/dictionary.hpp"

#include <string>
#include <vector>

namespace sph {

template <int D> struct FluidProperties {
    double rho0 = 1000.0;   // reference density [kg/m^3]
    double nu = 0.0;        // kinematic viscosity [m^2/s]; 0 = inviscid
    Vec<D> g = Vec<D>::Zero();  // gravity in the tank frame [m/s^2]
    double c0 = 0.0;        // sound speed [m/s]

    // Equation of state p = c0^2 (rho - rho0) (docs/theory.md "Time stepping") and its inverse.
    [[nodiscard]] double pressure(double rho) const { return c0 * c0 * (rho - rho0); }
    [[nodiscard]] double density(double p) const { return rho0 + p / (c0 * c0); }
};

[[nodiscard]] const std::vector<std::string>& fluidPropertiesKeys();

// Checks keys, types and ranges (rho0 > 0, nu >= 0, c0 > 0); messages name file and line.
template <int D> [[nodiscard]] FluidProperties<D> readFluidProperties(const Dictionary& dict);

} // namespace sph
