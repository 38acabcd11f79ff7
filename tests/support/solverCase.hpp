// Shared solver set-up for physics tests: a FluidSolver built from dictionary texts as sphFoam's run does.
#pragma once
#include "models/modelRegistry.hpp"
#include "models/schemeSettings.hpp"
#include "setup/initialState.hpp"
#include "solver/fluidSolver.hpp"

#include <functional>
#include <memory>
#include <string>
#include <utility>

namespace sphTest {

// What sphFoam's run does (solverRun.cpp): settings from the dictionaries, caseSetup's initial
// state, the model of sphSchemes, the domain box (walls + one spacing, exactly the domain on
// periodic axes), starting at `time`, step 0. `edit` may change the initial particles, and
// `editModel` the model's constants.
template <int D, class Edit>
sph::FluidSolver<D> solverFromText(const std::string& setupText, const std::string& physicalText,
                                   const std::string& schemesText, double cfl, double time, Edit&& edit,
                                   std::shared_ptr<sph::TankMotion> tank = {},
                                   const std::function<void(sph::ModelBase<D>&)>& editModel = {})
{
    const auto setup = sph::readSetupSettings<D>(sph::parseDictionary(setupText, "system/caseSetupDict"));
    const auto fluid =
        sph::readFluidProperties<D>(sph::parseDictionary(physicalText, "constant/physicalProperties"));
    const sph::Dictionary schemes = sph::parseDictionary(schemesText, "system/sphSchemes");
    const double hdx = schemes.getOrDefault<double>("hdx", 2.0);
    sph::SetupSummary summary;
    sph::ParticleSet<D> particles = sph::buildInitialState<D>(setup, fluid, hdx, summary);
    edit(particles);
    sph::SolverSetup<D> s;
    s.fluid = fluid;
    s.dx = setup.dx;
    s.h = hdx * setup.dx;
    s.cfl = cfl;
    for (int a = 0; a < D; ++a) {
        const double margin = setup.periodic[a] ? 0.0 : (summary.wallLayers + 1) * setup.dx;
        s.boxLo[a] = setup.domainMin[a] - margin;
        s.boxHi[a] = setup.domainMax[a] + margin;
    }
    s.periodic = setup.periodic;
    s.wallGuard = sph::readSchemeSettings(schemes).wallGuard && setup.walls;
    s.guardLo = setup.domainMin - sph::Vec<D>::Constant(0.5 * setup.dx);   // as solverRun.cpp
    s.guardHi = setup.domainMax + sph::Vec<D>::Constant(0.5 * setup.dx);
    s.wallVelocity = sph::WallVelocityRule<D>{sph::readSchemeSettings(schemes).wallVelocity, setup.domainMin, setup.domainMax};
    s.freeSurfaceEveryStage = sph::readSchemeSettings(schemes).freeSurfaceEveryStage;
    s.tank = std::move(tank);
    if (fluid.g.norm() > 0.0) s.up = -fluid.g.normalized();
    auto model = sph::makeModel<D>(schemes, fluid, sph::ModelContext{s.h, s.dx});
    if (editModel) editModel(*model);
    return sph::FluidSolver<D>(std::move(particles), s, std::move(model), time, 0);
}

} // namespace sphTest
