// The particle-shifting velocity of the quasi-Lagrangian models (docs/theory.md "Shifting at a wall", the
// delta-LES-SPH law): du_i = -l Ma c0 sum_j [1 + R (W_ij / W(dx))^n] grad_i W_ij V_j with
// l Ma c0 = l Umax, bounded by |du_i| <= Umax / 2; zero on free-surface particles, tangential
// (I - n n) du in the band near the free surface; zero on walls, and scaled by
// max(0, 1 - 2 sum_{j wall} W_ij V_j) near them, so that it fades out to 0 at a wall face (the ALE
// wall condition, docs/theory.md "Shifting at a wall").
#pragma once
#include "kernel/wendlandC2.hpp"
#include "stage/shiftingSettings.hpp"
#include "stage/stageFields.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace sph {

// The pair weight of the shift law, 1 + R (W_ij / W(dx))^n; a whole n (4 in every published
// setting) by repeated squaring: std::pow was a tenth of a deltaStarSPH step.
class ShiftWeight {
public:
    ShiftWeight() = default;   // 1 + 0 (W/W(dx))^0: no shift weight
    template <int D>
    ShiftWeight(const ShiftingSettings& s, const WendlandC2<D>& kernel, double dx)
        : R_(s.R), n_(s.n), inverseWdx_(1.0 / kernel.value(dx)),
          whole_(s.n >= 0.0 && s.n <= 64.0 && s.n == std::floor(s.n)), exponent_(whole_ ? static_cast<unsigned>(s.n) : 0u)
    {
    }
    [[nodiscard]] double operator()(double w) const
    {
        const double q = w * inverseWdx_;
        return 1.0 + R_ * (whole_ ? wholePower(q, exponent_) : std::pow(q, n_));
    }

private:
    static double wholePower(double x, unsigned n)
    {
        double result = 1.0;
        for (; n != 0; n >>= 1, x *= x)
            if (n & 1u) result *= x;
        return result;
    }
    double R_ = 0.0, n_ = 0.0, inverseWdx_ = 0.0;
    bool whole_ = true;
    unsigned exponent_ = 0;
};

// The neighbour sums of the shift of every fluid particle: sum_j [1 + R (W_ij/W(dx))^n] grad_i W_ij V_j
// and the walls' share sum_{j wall} W_ij V_j (1/2 on a flat wall face, 0 beyond 2h).
template <int D> struct ShiftSums {
    std::vector<Vec<D>> sum;
    std::vector<double> wallGamma;
};

// One pair's part of the sums (r = |r_ij|, gradientFactor = the kernel's at r); the renormalisation
// pass (operators/renormalisation.hpp) calls it in its own walk.
template <int D>
inline void addShiftPair(const StageFields<D>& f, std::size_t j, const Vec<D>& rij, double w, double gradientFactor,
                         const ShiftWeight& weight, Vec<D>& sum, double& wallGamma)
{
    sum += (weight(w) * f.volume[j] * gradientFactor) * rij;
    if (f.kind[j] != Kind::fluid) wallGamma += w * f.volume[j];
}

// du from the sums (scale = l Umax, the bound Umax / 2), with the free-surface and wall conditions;
// with gamma (the kernel sums Gamma_i) and minGamma > 0, zero where Gamma_i < minGamma.
template <int D>
void shiftingVelocityFromSums(const StageFields<D>& f, const ShiftSums<D>& sums, double lengthScale, double uMax,
                              const std::uint8_t* surface, const std::uint8_t* band, const Vec<D>* normal,
                              std::vector<Vec<D>>& shifting, const double* gamma = nullptr, double minGamma = 0.0);

} // namespace sph
