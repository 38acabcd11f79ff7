// The time step's diffusion limit (time/timeStep.hpp, time/diffusionStability.hpp): RK4's
// real-axis stability limit, the limit in stableTimeStep, and the lattice number against the
// eigenvalues of the diffusion operator on a periodic lattice.
#include "time/diffusionStability.hpp"
#include "time/timeStep.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

// The largest eigenvalue (times h) of the operator f_i -> sum_j (f_i - f_j) |grad W_ij| dx^D on a
// periodic lattice of `cells` spacings per side (nearest images): symmetric, positive semi-definite.
template <int D> double periodicLatticeEigenvalue(double hdx, int cells)
{
    const double dx = 1.0, period = cells * dx;
    const sph::WendlandC2<D> kernel(hdx * dx);
    int n = 1;
    for (int a = 0; a < D; ++a) n *= cells;
    auto site = [&](int index) {
        sph::Vec<D> r;
        for (int a = 0; a < D; ++a, index /= cells) r[a] = (index % cells) * dx;
        return r;
    };
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            if (i == j) continue;
            sph::Vec<D> r = site(i) - site(j);
            for (int a = 0; a < D; ++a) r[a] -= period * std::round(r[a] / period);
            const double w = std::abs(kernel.derivative(r.norm())) * std::pow(dx, D);
            A(i, j) -= w;
            A(i, i) += w;
        }
    return kernel.h() * Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
}

} // namespace

TEST_CASE("RK4's real-axis stability limit: |R(z)| = 1 at z = -2.7853, below 1 just inside", "[solver][timeStep]")
{
    auto R = [](double z) { return 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0; };
    const double z = -sph::rk4::realStabilityLimit;
    CHECK(std::abs(R(z)) == Approx(1.0).epsilon(1e-14));
    CHECK(std::abs(R(0.999 * z)) < 1.0);
    CHECK(std::abs(R(1.001 * z)) > 1.0);
}

TEST_CASE("time step: the diffusion limit 0.9 * 2.785 / rate, the shortest limit wins", "[solver][timeStep]")
{
    const double rate = 3.1 * 50.0 / 0.01;   // a 3D Riemann model, c0 = 50 m/s, h = 0.01 m
    CHECK(sph::diffusionTimeStep(rate) * rate == Approx(0.9 * 2.7852935634).epsilon(1e-10));
    CHECK(std::isinf(sph::diffusionTimeStep(0.0)));
    const sph::TimeStepLimits without{1.0, 0.01, 50.0, 0.0, 0.0};
    const sph::TimeStepLimits with{1.0, 0.01, 50.0, 0.0, rate};
    CHECK(sph::stableTimeStep(without, 0.0, 0.0) == Approx(0.01 / 50.0));
    CHECK(sph::stableTimeStep(with, 0.0, 0.0) == Approx(sph::diffusionTimeStep(rate)));
    CHECK(sph::stableTimeStep(with, 0.0, 0.0) < 0.81 * 0.01 / 50.0);
    const sph::TimeStepLimits small{0.5, 0.01, 50.0, 0.0, rate};   // a small CFL number rules
    CHECK(sph::stableTimeStep(small, 0.0, 0.0) == Approx(0.5 * 0.01 / 50.0));
}

TEST_CASE("limitedTimeStep names the limit that sets the step", "[solver][timeStep]")
{
    using sph::limitedTimeStep;
    const sph::TimeStepLimits acoustic{1.0, 0.01, 50.0, 0.0, 0.0};
    CHECK(std::string(limitedTimeStep(acoustic, 0.0, 0.0).limit) == "acoustic");
    CHECK(limitedTimeStep(acoustic, 0.0, 0.0).dt == Approx(0.01 / 50.0));
    const sph::TimeStepLimits viscous{1.0, 0.01, 50.0, 1e3, 0.0};   // an eddy viscosity gone wild
    CHECK(std::string(limitedTimeStep(viscous, 0.0, 0.0).limit) == "viscous");
    CHECK(limitedTimeStep(viscous, 0.0, 0.0).dt == Approx(0.125 * 1e-4 / 1e3));
    CHECK(std::string(limitedTimeStep(acoustic, 0.0, 1e12).limit) == "body force");
    CHECK(std::string(limitedTimeStep(sph::TimeStepLimits{1.0, 0.01, 50.0, 0.0, 1e9}, 0.0, 0.0).limit) ==
          "diffusion");
    CHECK(sph::stableTimeStep(viscous, 0.0, 0.0) == limitedTimeStep(viscous, 0.0, 0.0).dt);
}

TEST_CASE("lattice diffusion number: the largest eigenvalue of the diffusion operator on periodic lattices",
          "[solver][timeStep][riemann]")
{
    struct Row {
        int dimension;
        double hdx;
        int cells;
    };
    for (const Row row : {Row{2, 2.0, 16}, Row{2, 1.5, 16}, Row{3, 2.0, 10}}) {
        const double number = row.dimension == 2 ? sph::latticeDiffusionNumber<2>(sph::WendlandC2<2>(row.hdx), 1.0)
                                                 : sph::latticeDiffusionNumber<3>(sph::WendlandC2<3>(row.hdx), 1.0);
        const double eigenvalue = row.dimension == 2 ? periodicLatticeEigenvalue<2>(row.hdx, row.cells)
                                                     : periodicLatticeEigenvalue<3>(row.hdx, row.cells);
        std::printf("[lattice diffusion] %dD h/dx %.1f: number %.6f, largest eigenvalue on %d^%d %.6f\n", row.dimension,
                    row.hdx, number, row.cells, row.dimension, eigenvalue);
        // The periodic lattice has the wave vectors 2 pi m / (cells dx): a subset of those searched.
        CHECK(eigenvalue <= number * (1.0 + 1e-9));
        CHECK(eigenvalue >= 0.995 * number);
        // Independent of the spacing: the number is h times a rate that scales as 1/h.
        const double scaled = row.dimension == 2 ? sph::latticeDiffusionNumber<2>(sph::WendlandC2<2>(0.01 * row.hdx), 0.01)
                                                 : sph::latticeDiffusionNumber<3>(sph::WendlandC2<3>(0.01 * row.hdx), 0.01);
        CHECK(scaled == Approx(number).epsilon(1e-9));
    }
    // The reason for the limit: above RK4's 2.785 at CFL 1 in 3D (h = 2 dx), below it in 2D.
    CHECK(sph::latticeDiffusionNumber<3>(sph::WendlandC2<3>(2.0), 1.0) > sph::rk4::realStabilityLimit);
    CHECK(sph::latticeDiffusionNumber<2>(sph::WendlandC2<2>(2.0), 1.0) < sph::rk4::realStabilityLimit);
}
