// riemannSPH and rhodSPH, one composition per limiter (the limiter is a type of the terms, so
// the pair loop has no branch on it).
#include "models/riemannModels.hpp"

#include "models/riemannSettings.hpp"
#include "models/shiftingSettingsReader.hpp"
#include "models/withViscosity.hpp"
#include "terms/aleTerms.hpp"
#include "terms/continuity.hpp"
#include "terms/pressureGradient.hpp"
#include "terms/riemannFluxes.hpp"
#include "time/diffusionStability.hpp"

namespace sph {

namespace {

template <int D, class Limiter>
std::unique_ptr<ModelBase<D>> compose(const std::string& name, const Dictionary& schemes,
                                      const FluidProperties<D>& fluid, const LesSettings& les, const ModelContext& c,
                                      const RiemannSettings& riemann)
{
    const RiemannDensityDiffusion<D, Limiter> thetaRho(fluid.rho0, fluid.c0);
    const RiemannVelocityDiffusion<D, Limiter> thetaU(fluid.rho0, fluid.c0, riemann.dissipationSwitch(fluid.c0));
    if (name == "riemannSPH")
        return withViscosity<D>(name, fluid, les, c, CentredContinuity<D>{}, thetaRho, ConservativePressureGradient<D>{},
                                thetaU);
    // rhodSPH: as deltaStarSPH with the Riemann terms in place of the adaptive delta diffusion;
    // `rhodSPH { pressureGradient hybridEnergyConsistent | hybrid; }` as deltaStarSPH's (default
    // hybridEnergyConsistent: with the seed's form as written the still tank does not stay still).
    bool energyConsistent = true;
    if (schemes.found("rhodSPH")) {
        const Dictionary& d = schemes.subDict("rhodSPH");
        d.checkKnownKeys({"pressureGradient"});
        if (d.found("pressureGradient"))
            energyConsistent = d.getChoice("pressureGradient", {"hybrid", "hybridEnergyConsistent"}, "pressure gradient") ==
                               "hybridEnergyConsistent";
    }
    auto model = withViscosity<D>(name, fluid, les, c, CentredContinuity<D>{}, AleContinuity<D>{}, thetaRho,
                                  HybridPressureGradient<D>(energyConsistent), thetaU, AleMomentum<D>(fluid.rho0));
    model->constants().shifting = readShiftingSettings(schemes);
    return model;
}

} // namespace

template <int D>
std::unique_ptr<ModelBase<D>> makeRiemannModel(const std::string& name, const Dictionary& schemes,
                                               const FluidProperties<D>& fluid, const LesSettings& les,
                                               const ModelContext& c)
{
    const RiemannSettings riemann = readRiemannSettings(schemes);
    std::unique_ptr<ModelBase<D>> model;
    switch (riemann.limiter) {
    case RiemannLimiter::none: model = compose<D, NoReconstruction>(name, schemes, fluid, les, c, riemann); break;
    case RiemannLimiter::minmod: model = compose<D, MinmodLimiter>(name, schemes, fluid, les, c, riemann); break;
    case RiemannLimiter::vanLeer: model = compose<D, VanLeerLimiter>(name, schemes, fluid, les, c, riemann); break;
    case RiemannLimiter::vanAlbada: model = compose<D, VanAlbadaLimiter>(name, schemes, fluid, les, c, riemann); break;
    }
    // Theta^rho is the diffusion c0 (rho_i / rho0) sum_j (rho_j - rho_i) |grad W| V_j (the limited
    // jump of a lattice's fastest mode is the whole jump): its fastest lattice mode decays at
    // latticeDiffusionNumber c0 / h, which RK4 at CFL 1 does not damp in 3D (docs/theory.md).
    if (model) model->constants().diffusionRate = latticeDiffusionNumber<D>(WendlandC2<D>(c.h), c.dx) * fluid.c0 / c.h;
    return model;
}

template std::unique_ptr<ModelBase<2>> makeRiemannModel<2>(const std::string&, const Dictionary&,
                                                           const FluidProperties<2>&, const LesSettings&,
                                                           const ModelContext&);
template std::unique_ptr<ModelBase<3>> makeRiemannModel<3>(const std::string&, const Dictionary&,
                                                           const FluidProperties<3>&, const LesSettings&,
                                                           const ModelContext&);

} // namespace sph
