// WendlandC2<D>: the Wendland C2 smoothing kernel in 2D and 3D with support radius 2h
// (docs/theory.md "The equations as composed terms"). Header-only; the hot functions are inline and branch once.
#pragma once
#include "core/error.hpp"
#include "core/vec.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace sph {

template <int D> class WendlandC2 {
    static_assert(D == 2 || D == 3, "WendlandC2 is defined for D = 2 and D = 3");

  public:
    explicit WendlandC2(double h) : h_(h)
    {
        if (!(h > 0.0) || !std::isfinite(h)) {
            throw Error("WendlandC2: smoothing length h must be positive and finite, got " +
                        std::to_string(h));
        }
        invH_ = 1.0 / h;
        alpha_ =
            D == 2 ? 7.0 / (4.0 * std::numbers::pi * h * h) : 21.0 / (16.0 * std::numbers::pi * h * h * h);
        derivativeScale_ = -5.0 * alpha_ * invH_;
        gradientScale_ = derivativeScale_ * invH_;
        support_ = 2.0 * h;
        support2_ = support_ * support_;
    }

    [[nodiscard]] double h() const { return h_; }
    [[nodiscard]] double support() const { return support_; }         // R = 2h
    [[nodiscard]] double supportSquared() const { return support2_; } // R^2, for r2 tests
    [[nodiscard]] double alpha() const { return alpha_; }             // W(0)

    // W(r) = alpha (1 - q/2)^4 (2q + 1), q = r/h < 2.
    [[nodiscard]] double value(double r) const
    {
        const double q = r * invH_;
        if (q >= 2.0) return 0.0;
        const double t = 1.0 - 0.5 * q;
        const double t2 = t * t;
        return alpha_ * t2 * t2 * (2.0 * q + 1.0);
    }

    // dW/dr = -5 alpha/h q (1 - q/2)^3 <= 0.
    [[nodiscard]] double derivative(double r) const
    {
        const double q = r * invH_;
        if (q >= 2.0) return 0.0;
        const double t = 1.0 - 0.5 * q;
        return derivativeScale_ * q * t * t * t;
    }

    // (dW/dr)/r = -5 alpha/h^2 (1 - q/2)^3: finite at r = 0, so grad W = gradientFactor * r_ij
    // needs no division by r.
    [[nodiscard]] double gradientFactor(double r) const
    {
        const double q = r * invH_;
        if (q >= 2.0) return 0.0;
        const double t = 1.0 - 0.5 * q;
        return gradientScale_ * t * t * t;
    }

    // grad_i W_ij = dW/dr r_ij / r with r_ij = r_i - r_j: points from i towards j; 0 at r = 0.
    [[nodiscard]] Vec<D> gradient(const Vec<D>& rij, double r) const { return gradientFactor(r) * rij; }

  private:
    double h_;
    double invH_ = 0.0;
    double alpha_ = 0.0;
    double derivativeScale_ = 0.0; // -5 alpha / h
    double gradientScale_ = 0.0;   // -5 alpha / h^2
    double support_ = 0.0;
    double support2_ = 0.0;
};

} // namespace sph
