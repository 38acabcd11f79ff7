// Model compositions of Table I (architecture.md). standardSPH: conservative pressure gradient,
// no diffusion; deltaSPH: + delta density diffusion; deltaStarSPH: shifting with the ALE terms,
// adaptive diffusion, hybrid pressure gradient; riemannSPH and rhodSPH in riemannModels.cpp.
// Each with the viscous term the scene needs.
#include "models/modelRegistry.hpp"

#include "core/error.hpp"
#include "models/lesSettings.hpp"
#include "models/riemannModels.hpp"
#include "models/schemeSettings.hpp"
#include "models/shiftingSettingsReader.hpp"
#include "models/withViscosity.hpp"
#include "terms/aleTerms.hpp"
#include "terms/continuity.hpp"
#include "terms/densityDiffusion.hpp"
#include "terms/pressureGradient.hpp"

namespace sph {

template <int D>
std::unique_ptr<ModelBase<D>> makeModel(const Dictionary& schemes, const FluidProperties<D>& fluid,
                                        const ModelContext& c)
{
    const SchemeSettings settings = readSchemeSettings(schemes);
    const LesSettings les = readLesSettings(schemes);
    const std::string& name = settings.model;
    if (name == "standardSPH")
        return withViscosity<D>(name, fluid, les, c, CentredContinuity<D>{}, ConservativePressureGradient<D>{});
    if (name == "deltaSPH") {
        double delta = 0.1;
        if (schemes.found("deltaSPH")) {
            const Dictionary& d = schemes.subDict("deltaSPH");
            d.checkKnownKeys({"delta"});
            delta = d.getOrDefault<double>("delta", 0.1);
            if (delta < 0.0) d.fail(d.entry("delta").line, "'delta' must be non-negative");
        }
        return withViscosity<D>(name, fluid, les, c, CentredContinuity<D>{}, ConservativePressureGradient<D>{},
                                DeltaDensityDiffusion<D>(delta * c.h * fluid.c0));
    }
    if (name == "deltaStarSPH") {
        // Table I: PST + adaptive (LES) delta diffusion on continuity + hybrid pressure gradient,
        // in the quasi-Lagrangian form (ALE terms).
        // deltaStarSPH { pressureGradient hybridEnergyConsistent; } (docs/theory.md, "delta*-SPH in
        // a still tank"): hybrid = seed Eq. 3 as written, hybridEnergyConsistent = its inner form
        // plus 2 p_i sum grad W V_j (the default), conservative = Eq. 2 C everywhere.
        // deltaMax (in h c0, 0: no cap) bounds the adaptive diffusivity delta_i (docs/theory.md,
        // "Bounded adaptive diffusivity"); default 0.1, the delta-SPH value.
        std::string gradient = "hybridEnergyConsistent";
        double deltaMax = 0.1;
        if (schemes.found("deltaStarSPH")) {
            const Dictionary& d = schemes.subDict("deltaStarSPH");
            d.checkKnownKeys({"pressureGradient", "deltaMax"});
            if (d.found("pressureGradient"))
                gradient = d.getChoice("pressureGradient", {"hybrid", "hybridEnergyConsistent", "conservative"},
                                       "pressure gradient");
            deltaMax = d.getOrDefault<double>("deltaMax", deltaMax);
            if (deltaMax < 0.0) d.fail(d.entry("deltaMax").line, "'deltaMax' must be non-negative (0: no cap)");
        }
        const ShiftingSettings shifting = readShiftingSettings(schemes);
        std::unique_ptr<ModelBase<D>> model;
        if (gradient == "conservative")
            model = withViscosity<D>(name, fluid, les, c, CentredContinuity<D>{}, AleContinuity<D>{},
                                     ConservativePressureGradient<D>{}, AdaptiveDensityDiffusion<D>{},
                                     AleMomentum<D>(fluid.rho0));
        else
            model = withViscosity<D>(name, fluid, les, c, CentredContinuity<D>{}, AleContinuity<D>{},
                                     HybridPressureGradient<D>(gradient == "hybridEnergyConsistent"),
                                     AdaptiveDensityDiffusion<D>{}, AleMomentum<D>(fluid.rho0));
        const double l = les.lengthOverDx * c.dx;
        model->constants().diffusivityScale2 = (les.Cdelta * l) * (les.Cdelta * l);
        model->constants().diffusivityMax = deltaMax * c.h * fluid.c0;
        model->constants().shifting = shifting;
        return model;
    }
    if (name == "riemannSPH" || name == "rhodSPH") return makeRiemannModel<D>(name, schemes, fluid, les, c);
    throw Error(schemes.file() + ": model '" + name +
                "' is not available in this version (available: standardSPH deltaSPH riemannSPH rhodSPH deltaStarSPH)");
}

template std::unique_ptr<ModelBase<2>> makeModel<2>(const Dictionary&, const FluidProperties<2>&, const ModelContext&);
template std::unique_ptr<ModelBase<3>> makeModel<3>(const Dictionary&, const FluidProperties<3>&, const ModelContext&);

} // namespace sph
