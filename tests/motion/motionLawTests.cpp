// Motion laws against closed forms: the table spline (exact for linear data, converging to a
// smooth motion, C2 at the knots, clear errors) and the spring-mounted tank's RK4 stages
// against the damped oscillator.
#include "core/error.hpp"
#include "physics/motionTable.hpp"
#include "physics/springMountedTank.hpp"
#include "time/rungeKutta4.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace {

std::filesystem::path writeTable(const std::string& name, const std::string& text)
{
    const auto dir = std::filesystem::temp_directory_path() / "sphMotionTests";
    std::filesystem::create_directories(dir);
    const auto file = dir / name;
    std::ofstream(file) << text;
    return file;
}

std::string messageOf(const std::filesystem::path& file)
{
    try {
        (void)sph::readMotionTable(file);
    } catch (const sph::Error& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST_CASE("motion table: linear data is reproduced exactly, with zero acceleration", "[motion][table]")
{
    sph::MotionTable t({0.0, 0.1, 0.25, 0.4}, {1.0, 1.2, 1.5, 1.8}, "test");
    for (double x : {0.0, 0.03, 0.1, 0.2, 0.33, 0.4}) {
        CHECK(t.displacement(x) == Approx(1.0 + 2.0 * x).margin(1e-14));
        CHECK(t.velocity(x) == Approx(2.0).margin(1e-12));
        CHECK(t.acceleration(x) == Approx(0.0).margin(1e-10));
    }
}

TEST_CASE("motion table: a sampled heave motion is recovered to second order in z'' and is C2 at the knots",
          "[motion][table]")
{
    const double w = 2.0 * std::numbers::pi * 6.51, A = 0.057;
    auto errorAt = [&](int perPeriod) {
        const double T = 2.0 * std::numbers::pi / w, dt = T / perPeriod;
        std::vector<double> ts, zs;
        for (int k = 0; k <= 4 * perPeriod; ++k) {
            ts.push_back(k * dt);
            zs.push_back(A * std::cos(w * k * dt));
        }
        sph::MotionTable t(ts, zs, "test");
        double worst = 0.0;
        // Away from the natural ends (z'' = 0 there, not the motion's): the middle two periods.
        for (double x = T; x <= 3.0 * T; x += dt / 7.3) worst = std::max(worst, std::abs(t.acceleration(x) + A * w * w * std::cos(w * x)));
        // Continuity of z, z', z'' at an inner knot (both sides).
        const double knot = ts[2 * perPeriod], e = 1e-9 * T;
        CHECK(t.displacement(knot - e) == Approx(t.displacement(knot + e)).margin(1e-9));
        CHECK(t.velocity(knot - e) == Approx(t.velocity(knot + e)).margin(1e-6));
        CHECK(t.acceleration(knot - e) == Approx(t.acceleration(knot + e)).margin(1e-4 * A * w * w));
        return worst / (A * w * w);
    };
    const double coarse = errorAt(20), fine = errorAt(40);
    INFO("relative z'' error, 20 and 40 samples per period: " << coarse << ", " << fine);
    CHECK(coarse < 0.02);
    CHECK(fine < coarse / 3.0);   // second order: ~4x
}

TEST_CASE("motion table: bad files and times outside the table give one message naming the file", "[motion][table]")
{
    CHECK_THAT(messageOf(writeTable("missing.dat", "") .parent_path() / "nope.dat"),
               Catch::Contains("nope.dat") && Catch::Contains("cannot open"));
    CHECK_THAT(messageOf(writeTable("bad.dat", "# t z\n0 0\n0.1 x\n")), Catch::Contains("bad.dat line 3"));
    CHECK_THAT(messageOf(writeTable("three.dat", "0 0 1\n")), Catch::Contains("three.dat line 1"));
    CHECK_THAT(messageOf(writeTable("order.dat", "0 0\n0.2 1\n0.1 2\n")),
               Catch::Contains("order.dat line 3") && Catch::Contains("does not increase"));
    CHECK_THAT(messageOf(writeTable("one.dat", "0 0\n")), Catch::Contains("at least 2 rows"));
    const sph::MotionTable t = sph::readMotionTable(writeTable("ok.dat", "// comment\n0 0\n\n0.5 1 # end\n1 0\n"));
    CHECK(t.lastTime() == 1.0);
    try {
        (void)t.acceleration(1.5);
        FAIL("no error outside the table");
    } catch (const sph::Error& e) {
        CHECK_THAT(std::string(e.what()), Catch::Contains("ok.dat") && Catch::Contains("outside the table"));
    }
}

TEST_CASE("spring-mounted tank: RK4 stages reproduce the damped oscillator to fourth order", "[motion][sdof]")
{
    // No fluid force (F = 0): Mt z'' = -k z - c z'.
    const sph::SpringMountedTank::Parameters p{5.0, 4000.0, 8.0};
    const double M = p.tankMass, w0 = std::sqrt(p.stiffness / M), zeta = p.damping / (2.0 * M * w0);
    const double wd = w0 * std::sqrt(1.0 - zeta * zeta), z0 = 0.05;
    auto exact = [&](double t) { return z0 * std::exp(-zeta * w0 * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)); };
    auto errorWith = [&](int steps) {
        sph::SpringMountedTank tank(p, z0, 0.0);
        const double tEnd = 0.5, dt = tEnd / steps;
        for (int n = 0; n < steps; ++n) {
            for (int s = 0; s < 4; ++s) (void)tank.stage(s, n * dt + sph::rk4::c[s] * dt, dt, 0.0);
            tank.accept(dt);
        }
        return std::abs(tank.current(tEnd).displacement - exact(tEnd)) / z0;
    };
    const double e1 = errorWith(200), e2 = errorWith(400);
    INFO("relative error with 200 and 400 steps: " << e1 << ", " << e2);
    CHECK(e1 < 1e-5);
    CHECK(e1 / e2 > 12.0);   // fourth order: 16
    // The acceleration of the accepted state is the law's.
    sph::SpringMountedTank tank(p, z0, 0.1);
    CHECK(tank.current(0.0).acceleration == Approx((-p.stiffness * z0 - p.damping * 0.1) / M));
}
