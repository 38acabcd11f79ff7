// The powers of the energy budget (functionObjects/energyPowers.hpp) at one RK stage of the real
// solver pipeline: each part's power is the sum of the energy weights times that term's rates,
// evaluated here by a single-term model and a hand loop; the parts add up to the model; the
// centred exchange cancels among fluid particles; P_V <= 0; P_omega of a rigid rotation.
#include "functionObjects/energyPowers.hpp"
#include "models/riemannSettings.hpp"
#include "operators/vorticity.hpp"
#include "solverCase.hpp"
#include "terms/aleTerms.hpp"
#include "terms/continuity.hpp"
#include "terms/densityDiffusion.hpp"
#include "terms/pressureGradient.hpp"
#include "terms/riemannFluxes.hpp"
#include "terms/viscousForce.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <map>
#include <random>

using sph::Kind;
using sph::Vec;

namespace {

// A 0.2 m x 0.2 m tank with walls, water to 0.12 m, dx = 0.01, random velocities and densities.
const std::string tankSetup = "dimension 2; dx 0.01; domain { min (0 0); max (0.2 0.2); } walls { layers auto; }"
                              "regions { water { shape box; min (0 0); max (0.2 0.12); pressure hydrostatic; } }";
// The same water without walls (a free block in a larger box).
const std::string blockSetup = "dimension 2; dx 0.01; domain { min (-0.1 -0.1); max (0.3 0.3); }"
                               "regions { water { shape box; min (0 0); max (0.2 0.12); } }";
const std::string water = "rho0 1000; nu 1e-4; g (0 -9.81); c0 20;";

void randomise(sph::ParticleSet<2>& p, unsigned seed, double speed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != Kind::fluid) continue;
        p.velocity[i] = speed * Vec<2>(u(rng), u(rng));
        p.density[i] *= 1.0 + 0.003 * u(rng);
        p.position[i] += 0.1 * 0.01 * Vec<2>(u(rng), u(rng));
    }
}

// Calls `check` with the first stage of one step of the model.
class Capture : public sph::StageObserver<2> {
public:
    explicit Capture(std::function<void(const sph::StageState<2>&)> check) : check_(std::move(check)) {}
    void stage(const sph::StageState<2>& s) override
    {
        if (s.stage == 0 && !done) {
            done = true;
            check_(s);
        }
    }
    bool done = false;

private:
    std::function<void(const sph::StageState<2>&)> check_;
};

template <class Edit> void atFirstStage(const std::string& setup, const std::string& schemes, Edit edit,
                                        std::function<void(const sph::StageState<2>&)> check)
{
    auto solver = sphTest::solverFromText<2>(setup, water, schemes, 1.0, 0.0, edit);
    Capture capture(std::move(check));
    solver.addStageObserver(&capture);
    solver.advance(1.0);
    REQUIRE(capture.done);
}

// Hand sum of the energy weights times the rates of a single-term model.
template <class Term> double handPower(const sph::StageState<2>& s, const Term& term)
{
    const sph::Model<2, Term> single("single", term);
    sph::Rates<2> r;
    r.resize(s.fields->size);
    single.rates(*s.fields, s.particles->position, *s.cells, *s.kernel, r);
    const sph::StageFields<2>& f = *s.fields;
    double sum = 0.0;
    for (std::size_t i = 0; i < f.size; ++i) {
        if (f.kind[i] != Kind::fluid) continue;
        const double m = s.particles->mass[i], p = f.pressure[i], rho = f.density[i];
        sum += m * f.velocity[i].dot(r.dudt[i]) + m * p / (rho * rho) * r.drhodt[i];
    }
    return sum;
}

std::map<std::string, double> partPowers(const sph::StageState<2>& s)
{
    sph::EnergyPowers<2> powers;
    const sph::StagePowers p = powers.compute(s);
    const std::vector<sph::EnergyPart> parts = s.model->energyParts();
    std::map<std::string, double> out;
    for (std::size_t k = 0; k < parts.size(); ++k) out[parts[k].name] += p.parts[k];
    out["@wall"] = p.wall;
    out["@viscous"] = p.viscous;
    out["@shift"] = p.shift;
    out["@enstrophy"] = p.enstrophy;
    return out;
}

// The parts' rates add up to the model's rates (fluid particles).
void partsAddUp(const sph::StageState<2>& s)
{
    std::vector<sph::Rates<2>> parts;
    s.model->partRates(*s.fields, s.particles->position, *s.cells, *s.kernel, parts);
    sph::Rates<2> model;
    model.resize(s.fields->size);
    s.model->rates(*s.fields, s.particles->position, *s.cells, *s.kernel, model);
    double worst = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < s.fields->size; ++i) {
        if (s.fields->kind[i] != Kind::fluid) continue;
        Vec<2> du = Vec<2>::Zero();
        double drho = 0.0;
        for (const sph::Rates<2>& r : parts) {
            du += r.dudt[i];
            drho += r.drhodt[i];
        }
        worst = std::max({worst, (du - model.dudt[i]).norm(), std::abs(drho - model.drhodt[i])});
        scale = std::max({scale, model.dudt[i].norm(), std::abs(model.drhodt[i])});
    }
    CHECK(worst <= 1e-12 * scale);
}

} // namespace

TEST_CASE("energy powers: deltaSPH parts equal the hand sums of their terms", "[energy][powers]")
{
    atFirstStage(tankSetup, "model deltaSPH; deltaSPH { delta 0.1; }", [](auto& p) { randomise(p, 3, 0.3); },
                 [](const sph::StageState<2>& s) {
                     partsAddUp(s);
                     auto P = partPowers(s);
                     const double h = s.kernel->h();
                     const double delta = handPower(s, sph::DeltaDensityDiffusion<2>(0.1 * h * s.fluid->c0));
                     CHECK(P["deltaDiffusion"] == Approx(delta).epsilon(1e-12));
                     CHECK(P["deltaDiffusion"] < 0.0);
                     const double visc = handPower(s, sph::LaminarViscousForce<2>(s.fluid->nu, s.fluid->rho0));
                     CHECK(P["laminar"] == Approx(visc).epsilon(1e-12));
                     CHECK(P.count("eddy") == 0);   // no LES: no eddy part
                     CHECK(P["@viscous"] < 0.0);
                     const double wall = handPower(s, sph::CentredContinuity<2>{}) +
                                         handPower(s, sph::ConservativePressureGradient<2>{});
                     CHECK(P["@wall"] == Approx(wall).epsilon(1e-9));
                     CHECK(P["@shift"] == 0.0);
                 });
}

TEST_CASE("energy powers: the centred exchange cancels among fluid particles (no walls)", "[energy][powers]")
{
    atFirstStage(blockSetup, "model deltaSPH;", [](auto& p) { randomise(p, 5, 0.3); },
                 [](const sph::StageState<2>& s) {
                     auto P = partPowers(s);
                     const double continuity = handPower(s, sph::CentredContinuity<2>{});
                     const double pressure = handPower(s, sph::ConservativePressureGradient<2>{});
                     REQUIRE(std::abs(continuity) > 0.0);
                     CHECK(std::abs(P["@wall"]) < 1e-12 * std::abs(continuity));
                     CHECK(std::abs(continuity + pressure) < 1e-12 * std::abs(continuity));
                 });
}

TEST_CASE("energy powers: riemannSPH Theta^rho and Theta^u equal the hand sums and dissipate", "[energy][powers]")
{
    const std::string schemes = "model riemannSPH; riemann { limiter vanLeer; lowDissipation off; }";
    atFirstStage(tankSetup, schemes, [](auto& p) { randomise(p, 7, 0.3); }, [&](const sph::StageState<2>& s) {
        partsAddUp(s);
        auto P = partPowers(s);
        const sph::RiemannSettings rs =
            sph::readRiemannSettings(sph::parseDictionary(schemes, "system/sphSchemes"));
        const double rho0 = s.fluid->rho0, c0 = s.fluid->c0;
        const double thetaRho = handPower(s, sph::RiemannDensityDiffusion<2, sph::VanLeerLimiter>(rho0, c0));
        const double thetaU = handPower(
            s, sph::RiemannVelocityDiffusion<2, sph::VanLeerLimiter>(rho0, c0, rs.dissipationSwitch(c0)));
        CHECK(P["riemannDensity"] == Approx(thetaRho).epsilon(1e-12));
        CHECK(P["riemannVelocity"] == Approx(thetaU).epsilon(1e-12));
        CHECK(thetaU < 0.0);
        CHECK(thetaRho < 0.0);
    });
}

TEST_CASE("energy powers: deltaStarSPH ALE terms, adaptive diffusion and hybrid correction", "[energy][powers]")
{
    atFirstStage(tankSetup, "model deltaStarSPH; les { Cs 0.12; Cdelta 6; }", [](auto& p) { randomise(p, 11, 0.3); },
                 [](const sph::StageState<2>& s) {
                     partsAddUp(s);
                     auto P = partPowers(s);
                     const double rho0 = s.fluid->rho0;
                     CHECK(P["aleContinuity"] == Approx(handPower(s, sph::AleContinuity<2>{})).epsilon(1e-12));
                     CHECK(P["aleMomentum"] == Approx(handPower(s, sph::AleMomentum<2>(rho0))).epsilon(1e-12));
                     CHECK(P["adaptiveDiffusion"] ==
                           Approx(handPower(s, sph::AdaptiveDensityDiffusion<2>{})).epsilon(1e-12));
                     // hybrid = conservative + correction, the correction by hand (the model's
                     // default inner form, the source's Eq. 3: pressureGradient hybrid)
                     const double hybrid = handPower(s, sph::HybridPressureGradient<2>(false));
                     const double conservative = handPower(s, sph::ConservativePressureGradient<2>{});
                     CHECK(P["hybridPressureCorrection"] == Approx(hybrid - conservative).epsilon(1e-9));
                     CHECK(P["hybridPressureCorrection"] != 0.0);
                     // shifting: -sum m g.du
                     double shift = 0.0;
                     for (std::size_t i = 0; i < s.fields->size; ++i)
                         if (s.fields->kind[i] == Kind::fluid)
                             shift -= s.particles->mass[i] * s.fluid->g.dot(s.fields->shiftingVelocity[i]);
                     CHECK(P["@shift"] == Approx(shift).epsilon(1e-12));
                     CHECK(shift != 0.0);
                     // the model's viscous term (nu + nu_T in one pair sum) is evaluated as its two
                     // parts: laminar (nu) and eddy (nu_T), each its hand sum; together the term's
                     const double both = handPower(s, sph::EddyViscousForce<2>(s.fluid->nu, rho0));
                     const double laminar = handPower(s, sph::LaminarViscousForce<2>(s.fluid->nu, rho0));
                     const double eddy = handPower(s, sph::SubGridViscousForce<2>(rho0));
                     CHECK(P["laminar"] == Approx(laminar).epsilon(1e-12));
                     CHECK(P["eddy"] == Approx(eddy).epsilon(1e-12));
                     CHECK(P["@viscous"] == Approx(both).epsilon(1e-12));
                     CHECK(laminar + eddy == Approx(both).epsilon(1e-12));
                     CHECK(laminar < 0.0);
                     CHECK(eddy < 0.0);
                     CHECK(std::abs(eddy) > 1e-3 * std::abs(laminar));   // the LES acts in this state
                 });
}

TEST_CASE("energy powers: rhodSPH parts add up to the model", "[energy][powers]")
{
    atFirstStage(tankSetup, "model rhodSPH;", [](auto& p) { randomise(p, 13, 0.3); },
                 [](const sph::StageState<2>& s) {
                     partsAddUp(s);
                     auto P = partPowers(s);
                     CHECK(P.count("riemannDensity") == 1);
                     CHECK(P.count("hybridPressureCorrection") == 1);
                 });
}

// One neighbour walk for the model's rates and its parts' (ModelBase::ratesWithParts, the solver's
// stage with an energy object): the model's rates bit for bit those of rates(), so the energy object
// changes no run; the parts add up to them; and the observer that asks for the parts gets those of
// partRates().
namespace {

bool sameBits(const sph::StageFields<2>& f, const sph::Rates<2>& a, const sph::Rates<2>& b)
{
    for (std::size_t i = 0; i < f.size; ++i)
        if (f.kind[i] == Kind::fluid && (a.dudt[i] != b.dudt[i] || a.drhodt[i] != b.drhodt[i])) return false;
    return true;
}

class PartsCapture : public sph::StageObserver<2> {
public:
    void stage(const sph::StageState<2>& s) override
    {
        if (s.stage != 0 || done) return;
        done = true;
        REQUIRE(s.partRates != nullptr);
        std::vector<sph::Rates<2>> apart;
        s.model->partRates(*s.fields, s.particles->position, *s.cells, *s.kernel, apart);
        REQUIRE(apart.size() == s.partRates->size());
        for (std::size_t k = 0; k < apart.size(); ++k) CHECK(sameBits(*s.fields, apart[k], (*s.partRates)[k]));
    }
    [[nodiscard]] bool wantsPartRates() const override { return true; }
    bool done = false;
};

} // namespace

TEST_CASE("energy powers: one pass gives the model's and the parts' rates bit for bit", "[energy][powers]")
{
    const std::string schemes = GENERATE(as<std::string>{}, "model standardSPH;", "model deltaSPH;",
                                         "model deltaSPH; les { Cs 0.12; lengthOverDx 1; }", "model riemannSPH;",
                                         "model rhodSPH;", "model deltaStarSPH; les { Cs 0.12; Cdelta 6; }");
    INFO(schemes);
    atFirstStage(tankSetup, schemes, [](auto& p) { randomise(p, 17, 0.3); }, [](const sph::StageState<2>& s) {
        CHECK(s.partRates == nullptr);   // Capture does not ask for them
        const sph::StageFields<2>& f = *s.fields;
        sph::Rates<2> alone, fused;
        alone.resize(f.size);
        fused.resize(f.size);
        s.model->rates(f, s.particles->position, *s.cells, *s.kernel, alone);
        std::vector<sph::Rates<2>> partsFused;
        s.model->ratesWithParts(f, s.particles->position, *s.cells, *s.kernel, fused, partsFused);
        CHECK(sameBits(f, alone, fused));
        REQUIRE(partsFused.size() == s.model->energyParts().size());
        partsAddUp(s);
    });
    auto solver = sphTest::solverFromText<2>(tankSetup, water, schemes, 1.0, 0.0,
                                             [](auto& p) { randomise(p, 17, 0.3); });
    PartsCapture capture;
    solver.addStageObserver(&capture);
    solver.advance(1.0);
    CHECK(capture.done);
}

TEST_CASE("energy powers: a rigid rotation has P_V = 0 and P_omega = -mu |2 Omega|^2 V inside", "[energy][powers]")
{
    const double omega = 2.0;
    const Vec<2> c(0.1, 0.06);
    atFirstStage(blockSetup, "model deltaSPH;",
                 [&](auto& p) {
                     for (std::size_t i = 0; i < p.size(); ++i) {
                         const Vec<2> r = p.position[i] - c;
                         p.velocity[i] = omega * Vec<2>(-r[1], r[0]);
                         p.density[i] = 1000.0;
                     }
                 },
                 [&](const sph::StageState<2>& s) {
                     auto P = partPowers(s);
                     const double mu = s.fluid->rho0 * s.fluid->nu;
                     double volume = 0.0, expected = 0.0;
                     std::vector<sph::Mat<2>> L, G;
                     const sph::Mat<2>* grad = sph::stageVelocityGradient<2>(*s.fields, s.particles->position, *s.cells,
                                                                              *s.kernel, L, G);
                     int interior = 0;
                     for (std::size_t i = 0; i < s.fields->size; ++i) {
                         if (s.fields->kind[i] != Kind::fluid) continue;
                         volume += s.fields->volume[i];
                         expected -= mu * sph::curlSquared<2>(grad[i]) * s.fields->volume[i];
                         const Vec<2>& x = s.particles->position[i];
                         if (x[0] > 0.05 && x[0] < 0.15 && x[1] > 0.05 && x[1] < 0.07) {
                             ++interior;
                             CHECK(sph::curlSquared<2>(grad[i]) == Approx(4.0 * omega * omega).epsilon(1e-9));
                         }
                     }
                     REQUIRE(interior > 10);
                     CHECK(P["@enstrophy"] == Approx(expected).epsilon(1e-12));
                     // every particle with an invertible renormalisation sees the exact curl 2 Omega
                     CHECK(P["@enstrophy"] == Approx(-mu * 4.0 * omega * omega * volume).epsilon(1e-6));
                     // u_ij . r_ij = 0 for every pair: no viscous power; the scale is mu Omega^2 V
                     CHECK(std::abs(P["@viscous"]) < 1e-9 * mu * omega * omega * volume);
                 });
}
