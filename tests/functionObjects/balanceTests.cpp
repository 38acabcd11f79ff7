// Tests of the totals: conservation (exact sums), energy (energies against hand computation,
// viscous power of rigid motions, compression and against the force, time integrals) and front.
#include "case/caseDirectory.hpp"
#include "dictionary/dictionary.hpp"
#include "functionObjects/conservation.hpp"
#include "functionObjects/energy.hpp"
#include "functionObjects/front.hpp"
#include "solverCase.hpp"
#include "viewState.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace sph;
namespace fs = std::filesystem;

namespace {

constexpr double dx = 0.01;

struct State : sphTest::ViewState {
    State() : ViewState(dx)
    {
        fluid.rho0 = 1000.0;
        fluid.c0 = 20.0;
        fluid.g = Vec<2>(0.0, -9.81);
        fluid.nu = 1e-3;
    }
    // n x n particles of `kind` from `origin` with velocity u(x) and density rho(x).
    template <class U, class R> void addLattice(int n, const Vec<2>& origin, Kind kind, U u, R rho)
    {
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const Vec<2> x = origin + Vec<2>(i * dx, j * dx);
                set.add(x, u(x), rho(x), 0.0, 1000.0 * dx * dx, kind);
            }
    }
    void finish() { ViewState::finish(Vec<2>(-0.5, -0.5), Vec<2>(1.5, 1.5)); }
};

double density1000(const Vec<2>&) { return 1000.0; }

// P_V = sum_i u_i . F_i over fluid, F_i = V_i K sum_j mu pi_ij grad_i W_ij V_j, walls at u = 0
// (docs/theory.md "The equations as composed terms"), by brute force over all pairs.
double viscousPowerFromForce(const State& s)
{
    const double K = 8.0, mu = s.fluid.rho0 * s.fluid.nu;
    double p = 0.0;
    for (std::size_t i = 0; i < s.set.size(); ++i) {
        if (s.set.kind[i] != Kind::fluid) continue;
        Vec<2> F = Vec<2>::Zero();
        for (std::size_t j = 0; j < s.set.size(); ++j) {
            const Vec<2> rij = s.set.position[i] - s.set.position[j];
            const double r = rij.norm();
            if (j == i || r >= s.kernel.support()) continue;
            const Vec<2> uj = s.set.kind[j] == Kind::fluid ? s.set.velocity[j] : Vec<2>::Zero();
            const double pi = (s.set.velocity[i] - uj).dot(rij) / (r * r);
            F += mu * pi * (s.set.mass[j] / s.set.density[j]) * s.kernel.gradient(rij, r);
        }
        p += s.set.velocity[i].dot(K * (s.set.mass[i] / s.set.density[i]) * F);
    }
    return p;
}

fs::path freshCase(const std::string& tag)
{
    std::random_device rd;
    const fs::path p = fs::temp_directory_path() / ("sphFoam-" + tag + "-" + std::to_string(rd()));
    fs::remove_all(p);
    return p;
}

// The numbers of the last row of a .dat file.
std::vector<double> lastRow(const fs::path& file)
{
    std::ifstream in(file);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty() && line[0] != '#') last = line;
    std::istringstream row(last);
    std::vector<double> v;
    for (double x; row >> x;) v.push_back(x);
    return v;
}

} // namespace

TEST_CASE("conservation: fluid totals of a hand-made set are exact, walls left out", "[functionObjects][conservation]")
{
    ParticleSet<2> set;
    set.add(Vec<2>(0, 0), Vec<2>(1.0, -2.0), 1024.0, 0.0, 0.5, Kind::fluid);
    set.add(Vec<2>(1, 0), Vec<2>(0.25, 4.0), 512.0, 0.0, 1.25, Kind::fluid);
    set.add(Vec<2>(2, 0), Vec<2>(-3.0, 0.5), 2048.0, 0.0, 2.0, Kind::fluid);
    set.add(Vec<2>(3, 0), Vec<2>(100.0, 100.0), 1.0, 0.0, 1e3, Kind::wall);
    const FluidTotals<2> t = fluidTotals(set);
    CHECK(t.mass == 3.75);
    CHECK(t.momentum[0] == 0.5 * 1.0 + 1.25 * 0.25 - 2.0 * 3.0);
    CHECK(t.momentum[1] == -1.0 + 5.0 + 1.0);
    CHECK(t.volume == 0.5 / 1024.0 + 1.25 / 512.0 + 2.0 / 2048.0);
}

TEST_CASE("conservation: the errors are relative to the first row", "[functionObjects][conservation]")
{
    const fs::path root = freshCase("conservation");
    State s;
    s.addLattice(4, Vec<2>(0.1, 0.1), Kind::fluid, [](const Vec<2>&) { return Vec<2>(1.0, 0.0); }, density1000);
    s.finish();
    Conservation<2> c("mass", parseDictionary("type conservation;", "system/controlDict"), CaseDirectory(root), 0.0);
    c.execute(s.view(0.0));
    for (double& r : s.set.density) r = 1000.0 / 1.01;   // volume up by 1 %
    c.execute(s.view(0.5));
    const std::vector<double> v = lastRow(root / "postProcessing/mass/0/mass.dat");
    REQUIRE(v.size() == 7);   // time mass momentum_x momentum_y volume volumeError massError
    CHECK(v[0] == 0.5);
    CHECK(v[1] == Approx(16 * 0.1).epsilon(1e-14));
    CHECK(v[2] == Approx(16 * 0.1).epsilon(1e-14));
    CHECK(v[3] == 0.0);
    CHECK(v[4] == Approx(16 * 1e-4 * 1.01).epsilon(1e-14));
    CHECK(v[5] == Approx(0.01).epsilon(1e-10));
    CHECK(v[6] == 0.0);
    fs::remove_all(root);
}

TEST_CASE("energy: EK, EP, EC and PNF of a known state", "[functionObjects][energy]")
{
    State s;
    s.set.add(Vec<2>(0.1, 0.2), Vec<2>(1.0, 2.0), 1010.0, 0.0, 0.1, Kind::fluid);
    s.set.add(Vec<2>(0.3, 0.05), Vec<2>(-0.5, 0.0), 995.0, 0.0, 0.2, Kind::fluid);
    s.set.add(Vec<2>(0.5, 0.5), Vec<2>(0.0, 3.0), 1300.0, 0.0, 0.3, Kind::fluid);
    s.set.add(Vec<2>(0.0, 0.0), Vec<2>(5.0, 5.0), 1100.0, 0.0, 9.0, Kind::wall);
    s.finish();
    s.frameAcceleration = Vec<2>(0.0, 2.0);
    const EnergyTerms e = energyTerms(s.view());
    // By hand (long double for the elastic energy, whose closed form cancels near rho0).
    const long double c2 = 400.0L;
    auto ec = [&](long double m, long double r) { return m * c2 * (std::log(r / 1000.0L) + 1000.0L / r - 1.0L); };
    CHECK(e.kinetic == Approx(0.5 * (0.1 * 5.0 + 0.2 * 0.25 + 0.3 * 9.0)).epsilon(1e-12));
    CHECK(e.potential == Approx(9.81 * (0.1 * 0.2 + 0.2 * 0.05 + 0.3 * 0.5)).epsilon(1e-12));
    CHECK(e.elastic == Approx(double(ec(0.1L, 1010.0L) + ec(0.2L, 995.0L) + ec(0.3L, 1300.0L))).epsilon(1e-12));
    CHECK(e.nonInertialPower == Approx(-2.0 * (0.1 * 2.0 + 0.3 * 3.0)).epsilon(1e-12));
    // Small compressions: the series branch against the quadratic limit c0^2 (rho-rho0)^2 / (2 rho0^2).
    CHECK(elasticEnergyPerMass(1000.0, 1000.0, 20.0) == 0.0);
    const double y = 1e-6;
    CHECK(elasticEnergyPerMass(1000.0 * (1.0 + y), 1000.0, 20.0) == Approx(400.0 * y * y / 2.0).epsilon(1e-5));
    CHECK(elasticEnergyPerMass(1000.0 * (1.0 + y), 1000.0, 20.0) > 0.0);
    CHECK(elasticEnergyPerMass(1000.0 * (1.0 - y), 1000.0, 20.0) > 0.0);
}

TEST_CASE("energy: PV vanishes for rigid motion and is negative in compression", "[functionObjects][energy]")
{
    const Vec<2> c(0.2, 0.2);
    auto run = [&](auto velocity) {
        State s;
        s.addLattice(20, Vec<2>(0.1, 0.1), Kind::fluid, velocity, density1000);
        s.finish();
        return viscousPower(s.view());
    };
    const double compression = run([&](const Vec<2>& x) { return Vec<2>(-(x - c)); });
    CHECK(compression < 0.0);
    CHECK(run([](const Vec<2>&) { return Vec<2>(3.0, -1.0); }) == 0.0);
    // u = omega x (r - c): u_ij . r_ij = 0 up to round-off; the compression of the same speeds sets the scale.
    const double rotation = run([&](const Vec<2>& x) { return Vec<2>(-(x[1] - c[1]), x[0] - c[0]); });
    CHECK(std::abs(rotation) < 1e-12 * std::abs(compression));

    State inviscid;
    inviscid.fluid.nu = 0.0;
    inviscid.addLattice(5, Vec<2>(0.1, 0.1), Kind::fluid, [&](const Vec<2>& x) { return Vec<2>(-(x - c)); }, density1000);
    inviscid.finish();
    CHECK(viscousPower(inviscid.view()) == 0.0);
}

TEST_CASE("energy: PV equals u.F of the viscous force, wall pairs included", "[functionObjects][energy]")
{
    State s;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-0.2 * dx, 0.2 * dx), speed(-1.0, 1.0);
    s.addLattice(12, Vec<2>(0.1, 0.1), Kind::fluid, [&](const Vec<2>&) { return Vec<2>(speed(rng), speed(rng)); },
                 [&](const Vec<2>&) { return 1000.0 + 10.0 * speed(rng); });
    for (Vec<2>& x : s.set.position) x += Vec<2>(jitter(rng), jitter(rng));
    s.addLattice(12, Vec<2>(0.1, 0.1 - 4 * dx), Kind::wall, [](const Vec<2>&) { return Vec<2>(7.0, 7.0); }, density1000);
    s.finish();
    const double pv = viscousPower(s.view());
    CHECK(pv < 0.0);
    CHECK(pv == Approx(viscousPowerFromForce(s)).epsilon(1e-12));
}

// Records the stage powers and their RK-weighted sums, independently of the energy object.
class PowerLog : public StageObserver<2> {
public:
    void stage(const StageState<2>& s) override
    {
        const StagePowers p = powers_.compute(s);
        nonInertial += s.weight * p.nonInertial;
        viscous += s.weight * p.viscous;
        enstrophy += s.weight * p.enstrophy;
        enstrophyWall += s.weight * p.enstrophyWall;
        enstrophyEddy += s.weight * p.enstrophyEddy;
        numerical += s.weight * p.numerical(s.model->energyParts());
        weights += s.weight;
        ++stages;
    }
    double nonInertial = 0.0, viscous = 0.0, enstrophy = 0.0, enstrophyWall = 0.0, enstrophyEddy = 0.0, numerical = 0.0,
           weights = 0.0;
    int stages = 0;

private:
    EnergyPowers<2> powers_;
};

std::vector<std::string> headerColumns(const fs::path& file)
{
    std::ifstream in(file);
    std::string line, header;
    while (std::getline(in, line))
        if (line.rfind("# time", 0) == 0) header = line;
    std::istringstream words(header.substr(1));
    std::vector<std::string> names;
    for (std::string w; words >> w;) names.push_back(w);
    return names;
}

TEST_CASE("energy: the .dat file integrates the stage powers with the RK4 weights", "[functionObjects][energy]")
{
    const fs::path root = freshCase("energy");
    auto solver = sphTest::solverFromText<2>(
        "dimension 2; dx 0.01; domain { min (0 0); max (0.2 0.2); } walls { layers auto; }"
        "regions { water { shape box; min (0 0); max (0.2 0.1); pressure hydrostatic; velocity (\"3*y\" 0); } }",
        "rho0 1000; nu 1e-3; g (0 -9.81); c0 20;", "model deltaSPH;", 1.0, 0.0, [](ParticleSet<2>&) {});
    Energy<2> e("energy", parseDictionary("type energy;", "system/controlDict"), CaseDirectory(root), 0.0);
    PowerLog log;
    solver.addStageObserver(&e);
    solver.addStageObserver(&log);
    e.execute(solver.view());
    const double e0 = [&] { const EnergyTerms t = energyTerms(solver.view()); return t.kinetic + t.potential + t.elastic; }();
    double elapsed = 0.0;
    for (int k = 0; k < 3; ++k) {
        elapsed += solver.advance(1.0);
        solver.refreshDerivedFields();
        e.execute(solver.view());
    }
    CHECK(log.stages == 12);
    CHECK(log.weights == Approx(elapsed).epsilon(1e-14));   // b = 1/6 1/3 1/3 1/6 of each dt
    const fs::path file = root / "postProcessing/energy/0/energy.dat";
    const std::vector<std::string> names = headerColumns(file);
    const std::vector<std::string> leading{"time", "EK", "EP", "EC", "Etotal", "PNF", "WNF", "PV", "QV",
                                           "Pomega", "Qomega", "PN", "QN", "QNresidual"};
    REQUIRE(names.size() > leading.size());
    CHECK(std::vector<std::string>(names.begin(), names.begin() + 14) == leading);
    CHECK(std::find(names.begin(), names.end(), "QN_deltaDiffusion") != names.end());
    CHECK(std::find(names.begin(), names.end(), "QN_wall") != names.end());
    const std::vector<double> r = lastRow(file);
    REQUIRE(r.size() == names.size());
    auto col = [&](const std::string& n) { return r[std::size_t(std::find(names.begin(), names.end(), n) - names.begin())]; };
    const EnergyTerms t = energyTerms(solver.view());
    CHECK(col("EK") == t.kinetic);
    CHECK(col("WNF") == Approx(log.nonInertial).epsilon(1e-12));
    CHECK(col("QV") == Approx(log.viscous).epsilon(1e-12));
    CHECK(col("QV") < 0.0);
    CHECK(col("Qomega") == Approx(log.enstrophy).epsilon(1e-12));
    CHECK(col("Qomega") < 0.0);
    // the layer's lower rows and its sides are next to walls, the particles in the middle of the
    // upper half are not
    CHECK(col("Qomega_wall") == Approx(log.enstrophyWall).epsilon(1e-12));
    CHECK(col("Qomega_wall") < 0.0);
    CHECK(col("Qomega_wall") > col("Qomega"));
    CHECK(col("QN") == Approx(log.numerical).epsilon(1e-12));
    CHECK(col("QNresidual") == Approx(t.kinetic + t.potential + t.elastic - e0 - col("WNF") - col("QV")).epsilon(1e-9));
    fs::remove_all(root);
}

// With LES the viscous columns split into the viscosity's part and the eddy viscosity's: PV_laminar
// + PV_eddy = PV, Qomega_eddy the nu_T share of Qomega; without LES there is no eddy part.
TEST_CASE("energy: the laminar and eddy parts of QV and Qomega", "[functionObjects][energy]")
{
    for (const bool les : {true, false}) {
        INFO("les " << les);
        const fs::path root = freshCase(les ? "energyLes" : "energyLaminar");
        auto solver = sphTest::solverFromText<2>(
            "dimension 2; dx 0.01; domain { min (0 0); max (0.2 0.2); } walls { layers auto; }"
            "regions { water { shape box; min (0 0); max (0.2 0.1); pressure hydrostatic; velocity (\"3*y\" 0); } }",
            "rho0 1000; nu 1e-6; g (0 -9.81); c0 20;", les ? "model deltaSPH; les { Cs 0.12; }" : "model deltaSPH;", 1.0,
            0.0, [](ParticleSet<2>&) {});
        Energy<2> e("energy", parseDictionary("type energy;", "system/controlDict"), CaseDirectory(root), 0.0);
        PowerLog log;
        solver.addStageObserver(&e);
        solver.addStageObserver(&log);
        e.execute(solver.view());
        for (int k = 0; k < 3; ++k) {
            solver.advance(1.0);
            solver.refreshDerivedFields();
            e.execute(solver.view());
        }
        const fs::path file = root / "postProcessing/energy/0/energy.dat";
        const std::vector<std::string> names = headerColumns(file);
        const std::vector<double> r = lastRow(file);
        REQUIRE(r.size() == names.size());
        auto has = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) != names.end(); };
        auto col = [&](const std::string& n) {
            REQUIRE(has(n));
            return r[std::size_t(std::find(names.begin(), names.end(), n) - names.begin())];
        };
        CHECK(col("QV_laminar") < 0.0);
        CHECK(col("Qomega_eddy") == Approx(log.enstrophyEddy).epsilon(1e-12));
        if (les) {
            // in the shear 3 y the eddy viscosity nu_T = (Cs l)^2 ||D|| is above nu = 1e-6 m^2/s
            CHECK(col("QV_eddy") < 0.0);
            CHECK(col("QV_laminar") + col("QV_eddy") == Approx(col("QV")).epsilon(1e-12));
            CHECK(col("Qomega_eddy") < 0.0);
            CHECK(col("Qomega_eddy") > col("Qomega"));
            CHECK(std::abs(col("QV_eddy")) > std::abs(col("QV_laminar")));
        } else {
            CHECK_FALSE(has("QV_eddy"));
            CHECK(col("QV_laminar") == Approx(col("QV")).epsilon(1e-14));
            CHECK(col("Qomega_eddy") == 0.0);
        }
        fs::remove_all(root);
    }
}

TEST_CASE("front: the furthest fluid particle, and the furthest with 3 fluid neighbours", "[functionObjects][front]")
{
    State s;
    s.addLattice(10, Vec<2>(0.0, 0.0), Kind::fluid, [](const Vec<2>&) { return Vec<2>::Zero(); }, density1000);
    s.set.add(Vec<2>(0.7, 0.01), Vec<2>::Zero(), 1000.0, 0.0, 0.1, Kind::fluid);   // a droplet ahead
    s.set.add(Vec<2>(1.2, 0.0), Vec<2>::Zero(), 1000.0, 0.0, 0.1, Kind::wall);     // walls do not count
    s.set.add(Vec<2>(1.2, 0.01), Vec<2>::Zero(), 1000.0, 0.0, 0.1, Kind::wall);
    s.finish();
    const FrontPosition f = frontPosition(s.view(), Vec<2>(1.0, 0.0));
    CHECK(f.front == 0.7);
    CHECK(f.connected == Approx(9 * dx).epsilon(1e-14));
    const FrontPosition diagonal = frontPosition(s.view(), Vec<2>(1.0, 1.0).normalized());
    CHECK(diagonal.front == Approx(0.71 / std::sqrt(2.0)).epsilon(1e-14));
    // The lattice corner (9 dx, 9 dx) still has far more than 3 neighbours within 2h = 4 dx.
    CHECK(diagonal.connected == Approx(18 * dx / std::sqrt(2.0)).epsilon(1e-14));

    const fs::path root = freshCase("front");
    {
        Front<2> fo("surge", parseDictionary("type front; direction (2 0);", "system/controlDict"), CaseDirectory(root), 0.0);
        fo.execute(s.view(0.0));
    }
    const std::vector<double> r = lastRow(root / "postProcessing/surge/0/surge.dat");
    REQUIRE(r.size() == 3);
    CHECK(r[1] == 0.7);
    CHECK(r[2] == Approx(9 * dx).epsilon(1e-14));
    fs::remove_all(root);
}

// One step of a water region in a walled box with velocity u; the RK-weighted stage powers.
PowerLog oneStepPowers(const std::string& domainMax, const std::string& waterMin, const std::string& waterMax,
                       const std::string& velocity)
{
    auto solver = sphTest::solverFromText<2>(
        "dimension 2; dx 0.01; domain { min (0 0); max (" + domainMax + "); } walls { layers auto; }"
        "regions { water { shape box; min (" + waterMin + "); max (" + waterMax + "); velocity (" + velocity + "); } }",
        "rho0 1000; nu 1e-3; g (0 0); c0 20;", "model deltaSPH;", 1.0, 0.0, [](ParticleSet<2>&) {});
    PowerLog log;
    solver.addStageObserver(&log);
    solver.advance(1.0);
    return log;
}

TEST_CASE("energy: Pomega_wall is the part of Pomega from the fluid particles next to a wall", "[functionObjects][energy]")
{
    SECTION("a layer three particles thick on the floor: every particle is next to a wall")
    {
        const PowerLog log = oneStepPowers("0.2 0.2", "0 0", "0.2 0.03", "\"3*y\" 0");
        CHECK(log.enstrophy < 0.0);
        CHECK(log.enstrophyWall == log.enstrophy);
    }
    SECTION("a rotating square 0.1 m from every wall (support 0.04 m): none is")
    {
        const PowerLog log = oneStepPowers("0.3 0.3", "0.1 0.1", "0.2 0.2", "\"0.15-y\" \"x-0.15\"");
        CHECK(log.enstrophy < 0.0);
        CHECK(log.enstrophyWall == 0.0);
    }
}
