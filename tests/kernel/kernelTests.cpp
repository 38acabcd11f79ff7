// Tests of the Wendland C2 kernel: normalisation, derivative, support, gradient direction and
// the lattice sums (Shepard, gradient, renormalisation matrix) of docs/theory.md "The equations as composed terms".
#include "core/error.hpp"
#include "kernel/wendlandC2.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

using namespace sph;

namespace {

// Integral of W over the plane (D = 2) or space (D = 3) by composite Simpson in r.
template <int D> double integral(const WendlandC2<D>& w)
{
    const int n = 4000;
    const double dr = w.support() / n;
    double sum = 0.0;
    for (int k = 0; k <= n; ++k) {
        const double r = k * dr;
        const double weight = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        const double shell = D == 2 ? 2.0 * std::numbers::pi * r : 4.0 * std::numbers::pi * r * r;
        sum += weight * shell * w.value(r);
    }
    return sum * dr / 3.0;
}

template <int D> struct LatticeSums {
    double shepard = 0.0; // sum_j W_ij V_j
    Vec<D> gradient = Vec<D>::Zero();
    Mat<D> b = Mat<D>::Zero(); // sum_j (r_j - r_i) (x) grad_i W_ij V_j
};

// Sums over a Cartesian lattice of spacing dx around the particle i at the origin.
template <int D> LatticeSums<D> latticeSums(double dx, double hdx)
{
    const WendlandC2<D> w(hdx * dx);
    const int m = int(std::ceil(w.support() / dx)) + 1;
    const double volume = std::pow(dx, D);
    LatticeSums<D> s;
    const int mz = D == 3 ? m : 0;
    for (int k = -mz; k <= mz; ++k) {
        for (int jy = -m; jy <= m; ++jy) {
            for (int jx = -m; jx <= m; ++jx) {
                Vec<D> rj;
                rj[0] = jx * dx;
                rj[1] = jy * dx;
                if constexpr (D == 3) rj[2] = k * dx;
                const Vec<D> rij = -rj; // r_i - r_j with r_i = 0
                const double r = rij.norm();
                const Vec<D> g = w.gradient(rij, r);
                s.shepard += w.value(r) * volume;
                s.gradient += g * volume;
                s.b += (rj * g.transpose()) * volume;
            }
        }
    }
    return s;
}

} // namespace

TEST_CASE("WendlandC2 is normalised in 2D and 3D", "[kernel]")
{
    for (double h : {0.013, 1.0, 3.7}) {
        CHECK(std::abs(integral(WendlandC2<2>(h)) - 1.0) < 1e-10);
        CHECK(std::abs(integral(WendlandC2<3>(h)) - 1.0) < 1e-10);
    }
    CHECK(WendlandC2<2>(0.5).value(0.0) == Approx(7.0 / (4.0 * std::numbers::pi * 0.25)).epsilon(1e-14));
    CHECK(WendlandC2<3>(0.5).value(0.0) == Approx(21.0 / (16.0 * std::numbers::pi * 0.125)).epsilon(1e-14));
}

TEST_CASE("WendlandC2 derivative matches finite differences", "[kernel]")
{
    const double h = 0.7;
    const WendlandC2<2> w2(h);
    const WendlandC2<3> w3(h);
    const double e = 1e-6 * h;
    for (int k = 1; k < 200; ++k) {
        const double r = k * 0.01 * h;
        const double fd2 = (w2.value(r + e) - w2.value(r - e)) / (2 * e);
        const double fd3 = (w3.value(r + e) - w3.value(r - e)) / (2 * e);
        CHECK(std::abs(w2.derivative(r) - fd2) < 1e-7 * w2.alpha() / h);
        CHECK(std::abs(w3.derivative(r) - fd3) < 1e-7 * w3.alpha() / h);
        CHECK(w2.derivative(r) <= 0.0);
        CHECK(w3.derivative(r) <= 0.0);
        CHECK(w2.gradientFactor(r) * r == Approx(w2.derivative(r)).epsilon(1e-13).margin(1e-300));
        CHECK(w3.gradientFactor(r) * r == Approx(w3.derivative(r)).epsilon(1e-13).margin(1e-300));
    }
    // The gradient is the Cartesian gradient of W(|x|) with respect to r_i.
    const Vec<3> rij(0.31, -0.42, 0.77);
    const double r = rij.norm();
    const Vec<3> g = w3.gradient(rij, r);
    for (int a = 0; a < 3; ++a) {
        Vec<3> p = rij, m = rij;
        p[a] += e;
        m[a] -= e;
        CHECK(std::abs(g[a] - (w3.value(p.norm()) - w3.value(m.norm())) / (2 * e)) < 1e-7 * w3.alpha() / h);
    }
    CHECK(w2.derivative(0.0) == 0.0);
    CHECK(w2.gradient(Vec<2>::Zero(), 0.0).norm() == 0.0);
    CHECK(std::isfinite(w2.gradientFactor(0.0)));
    CHECK(w2.gradientFactor(0.0) == Approx(-5.0 * w2.alpha() / (h * h)));
}

TEST_CASE("WendlandC2 vanishes smoothly at the support radius 2h", "[kernel]")
{
    const double h = 1.3;
    const WendlandC2<2> w(h);
    CHECK(w.support() == 2 * h);
    CHECK(w.supportSquared() == Approx(4 * h * h));
    CHECK(w.value(2 * h) == 0.0);
    CHECK(w.derivative(2 * h) == 0.0);
    CHECK(w.gradientFactor(2 * h) == 0.0);
    CHECK(w.value(2 * h + 1e-3) == 0.0);
    CHECK(w.value(10 * h) == 0.0);
    // C2: W, W' and W'' tend to 0 at 2h (W ~ e^4, W' ~ e^3, W'' ~ e^2 with e = 2h - r).
    for (double e : {1e-2, 1e-3}) {
        const double r = 2 * h - e * h;
        const double second = (w.derivative(r + 1e-7) - w.derivative(r - 1e-7)) / 2e-7;
        // Leading terms: W = 5/16 alpha e^4, W' = -5/4 alpha/h e^3, W'' = 15/4 alpha/h^2 e^2.
        CHECK(w.value(r) < 0.32 * w.alpha() * std::pow(e, 4));
        CHECK(std::abs(w.derivative(r)) < 1.3 * w.alpha() / h * std::pow(e, 3));
        CHECK(std::abs(second) < 3.8 * w.alpha() / (h * h) * std::pow(e, 2));
    }
    CHECK_THROWS_AS(WendlandC2<2>(0.0), Error);
    CHECK_THROWS_AS(WendlandC2<3>(-1.0), Error);
}

TEST_CASE("grad_i W_ij points from i towards j", "[kernel]")
{
    const WendlandC2<2> w(0.1);
    const Vec<2> ri(0.3, 0.2), rj(0.37, 0.15);
    const Vec<2> rij = ri - rj;
    const Vec<2> g = w.gradient(rij, rij.norm());
    CHECK(g.dot(rj - ri) > 0.0);
    CHECK((g.normalized() - (rj - ri).normalized()).norm() < 1e-14);
    CHECK((w.gradient(-rij, rij.norm()) + g).norm() < 1e-14); // grad_i W_ij = -grad_j W_ji
}

TEST_CASE("Lattice sums of WendlandC2 (h = 2 dx and h = 1.4142 dx)", "[kernel][lattice]")
{
    for (double hdx : {2.0, 1.4142}) {
        const double dx = 0.01;
        const auto s2 = latticeSums<2>(dx, hdx);
        const auto s3 = latticeSums<3>(dx, hdx);
        // Observed (see the [.report] case): h = 2 dx: Shepard - 1 = 1.2e-3 (2D), 5.5e-4 (3D), B - I =
        // -8.0e-4 (2D), -5.9e-4 (3D); h = 1.4142 dx: 6.3e-3, 4.2e-3, -7.8e-3, -6.6e-3.
        const double tol = hdx == 2.0 ? 2e-3 : 1.5e-2;
        INFO("h/dx = " << hdx << ": 2D Shepard " << s2.shepard << ", B diag " << s2.b(0, 0) << "; 3D Shepard "
                       << s3.shepard << ", B diag " << s3.b(0, 0));
        CHECK(std::abs(s2.shepard - 1.0) < tol);
        CHECK(std::abs(s3.shepard - 1.0) < tol);
        CHECK(s2.gradient.norm() < 1e-12 / dx);
        CHECK(s3.gradient.norm() < 1e-12 / dx);
        CHECK((s2.b - Mat<2>::Identity()).norm() < tol);
        CHECK((s3.b - Mat<3>::Identity()).norm() < tol);
        CHECK(std::abs(s2.b(0, 1)) < 1e-13);
        CHECK(std::abs(s3.b(0, 2)) < 1e-13);
    }
}

TEST_CASE("Lattice sums: observed values", "[kernel][lattice][.report]")
{
    for (double hdx : {2.0, 1.4142}) {
        const auto s2 = latticeSums<2>(0.01, hdx);
        const auto s3 = latticeSums<3>(0.01, hdx);
        std::printf(
            "h/dx = %.4f  2D: sumW V - 1 = %+.3e  |sum gradW V| = %.1e  B - I diag = %+.3e  offdiag = %.1e\n",
            hdx, s2.shepard - 1.0, s2.gradient.norm(), s2.b(0, 0) - 1.0, s2.b(0, 1));
        std::printf(
            "h/dx = %.4f  3D: sumW V - 1 = %+.3e  |sum gradW V| = %.1e  B - I diag = %+.3e  offdiag = %.1e\n",
            hdx, s3.shepard - 1.0, s3.gradient.norm(), s3.b(0, 0) - 1.0, s3.b(0, 1));
    }
}
