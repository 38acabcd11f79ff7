// The registry: the model word of system/sphSchemes -> a compiled composition of terms
// (docs/architecture.md, "How a model is composed"), built once at start-up. Each model is one
// entry of modelRegistry(): its name, the sub-dictionaries of sphSchemes it reads, and its
// builder, which reads them, composes the model's terms and sets its pre-pass constants. The
// valid model names, the sphSchemes keys and the dispatch of makeModel all come from the table.
// Terms a scene does not need (the viscous term when nu = 0) are left out of the composition,
// not switched off per pair.
#pragma once
#include "dictionary/dictionary.hpp"
#include "models/lesSettings.hpp"
#include "models/model.hpp"
#include "physics/fluidProperties.hpp"

#include <memory>
#include <string>
#include <vector>

namespace sph {

struct ModelContext {
    double h = 0.0;     // smoothing length [m]
    double dx = 0.0;    // particle spacing [m]
};

// What a builder builds from: system/sphSchemes, the fluid, the LES settings of sphSchemes
// (read once for every model) and the resolution.
template <int D> struct ModelInput {
    const Dictionary& schemes;
    const FluidProperties<D>& fluid;
    const LesSettings& les;
    const ModelContext& context;
};

template <int D> using ModelBuilder = std::unique_ptr<ModelBase<D>> (*)(const std::string& name, const ModelInput<D>&);

// One model of the registry.
struct ModelEntry {
    std::string name;                    // the word of `model` in system/sphSchemes
    std::vector<std::string> keys;       // the sub-dictionaries of system/sphSchemes it reads
    ModelBuilder<2> build2;
    ModelBuilder<3> build3;

    template <int D> [[nodiscard]] ModelBuilder<D> builder() const
    {
        if constexpr (D == 2) return build2;
        else return build3;
    }
};

// The entry of a model whose builder is `Model::build<D>`.
template <class Model> [[nodiscard]] ModelEntry modelEntry(std::string name, std::vector<std::string> keys)
{
    return {std::move(name), std::move(keys), &Model::template build<2>, &Model::template build<3>};
}

// The models of Table I, in that order.
[[nodiscard]] const std::vector<ModelEntry>& modelRegistry();
[[nodiscard]] const std::vector<std::string>& modelNames();

// Reads the chosen model's sub-dictionaries of `schemes` (deltaSPH { delta; } ...), checks them,
// and returns the model.
template <int D>
[[nodiscard]] std::unique_ptr<ModelBase<D>> makeModel(const Dictionary& schemes, const FluidProperties<D>& fluid,
                                                      const ModelContext& context);

} // namespace sph
