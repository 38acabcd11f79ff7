// The Riemann-SPH models of Table I (architecture.md), compiled per limiter:
// riemannSPH = centred continuity + Theta^rho, conservative pressure gradient + Theta^u, no PST;
// rhodSPH    = the same Riemann terms + PST with the ALE terms + hybrid pressure gradient.
#pragma once
#include "dictionary/dictionary.hpp"
#include "models/lesSettings.hpp"
#include "models/model.hpp"
#include "models/modelRegistry.hpp"
#include "physics/fluidProperties.hpp"

#include <memory>
#include <string>

namespace sph {

// name is riemannSPH or rhodSPH; reads and checks the `riemann` (and for rhodSPH `shifting`)
// sub-dictionary of schemes.
template <int D>
[[nodiscard]] std::unique_ptr<ModelBase<D>> makeRiemannModel(const std::string& name, const Dictionary& schemes,
                                                             const FluidProperties<D>& fluid, const LesSettings& les,
                                                             const ModelContext& context);

} // namespace sph
