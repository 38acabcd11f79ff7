// The table of models (models/modelRegistry.hpp): one entry per model, defined with its terms in
// deltaModels.cpp (standardSPH, deltaSPH, deltaStarSPH) and riemannModels.cpp (riemannSPH,
// rhodSPH). A new model is one more entry here and its builder.
#include "models/modelRegistry.hpp"

#include "core/error.hpp"
#include "models/schemeSettings.hpp"

namespace sph {

ModelEntry standardSphModel();
ModelEntry deltaSphModel();
ModelEntry riemannSphModel();
ModelEntry rhodSphModel();
ModelEntry deltaStarSphModel();

const std::vector<ModelEntry>& modelRegistry()
{
    static const std::vector<ModelEntry> table{standardSphModel(), deltaSphModel(), riemannSphModel(), rhodSphModel(),
                                               deltaStarSphModel()};
    return table;
}

const std::vector<std::string>& modelNames()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const ModelEntry& e : modelRegistry()) n.push_back(e.name);
        return n;
    }();
    return names;
}

template <int D>
std::unique_ptr<ModelBase<D>> makeModel(const Dictionary& schemes, const FluidProperties<D>& fluid,
                                        const ModelContext& c)
{
    const SchemeSettings settings = readSchemeSettings(schemes);   // the model word is one of modelNames()
    const LesSettings les = readLesSettings(schemes);
    for (const ModelEntry& e : modelRegistry())
        if (e.name == settings.model) return e.builder<D>()(e.name, ModelInput<D>{schemes, fluid, les, c});
    throw Error(schemes.file() + ": model '" + settings.model + "' is not in the model registry");
}

template std::unique_ptr<ModelBase<2>> makeModel<2>(const Dictionary&, const FluidProperties<2>&, const ModelContext&);
template std::unique_ptr<ModelBase<3>> makeModel<3>(const Dictionary&, const FluidProperties<3>&, const ModelContext&);

} // namespace sph
