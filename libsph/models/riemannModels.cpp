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
    switch (riemann.limiter) {
    case RiemannLimiter::none: return compose<D, NoReconstruction>(name, schemes, fluid, les, c, riemann);
    case RiemannLimiter::minmod: return compose<D, MinmodLimiter>(name, schemes, fluid, les, c, riemann);
    case RiemannLimiter::vanLeer: return compose<D, VanLeerLimiter>(name, schemes, fluid, les, c, riemann);
    case RiemannLimiter::vanAlbada: return compose<D, VanAlbadaLimiter>(name, schemes, fluid, les, c, riemann);
    }
    return nullptr;
}

template std::unique_ptr<ModelBase<2>> makeRiemannModel<2>(const std::string&, const Dictionary&,
                                                           const FluidProperties<2>&, const LesSettings&,
                                                           const ModelContext&);
template std::unique_ptr<ModelBase<3>> makeRiemannModel<3>(const std::string&, const Dictionary&,
                                                           const FluidProperties<3>&, const LesSettings&,
                                                           const ModelContext&);

} // namespace sph
