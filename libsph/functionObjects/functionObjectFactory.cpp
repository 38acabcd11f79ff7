// The `functions` sub-dictionary of system/controlDict -> function objects, one per entry,
// named by its key; the type is checked first, then the keys the type knows. `enabled false;` (as in
// OpenFOAM) leaves an entry out.
#include "case/caseDirectory.hpp"
#include "dictionary/dictionary.hpp"
#include "functionObjects/conservation.hpp"
#include "functionObjects/energy.hpp"
#include "functionObjects/front.hpp"
#include "functionObjects/functionObject.hpp"
#include "functionObjects/probes.hpp"

namespace sph {

template <int D>
std::vector<std::unique_ptr<FunctionObject<D>>> makeFunctionObjects(const Dictionary& controlDict,
                                                                     const CaseDirectory& caseDir, double startTime)
{
    std::vector<std::unique_ptr<FunctionObject<D>>> objects;
    if (!controlDict.found("functions")) return objects;
    const Dictionary& functions = controlDict.subDict("functions");
    for (const std::string& name : functions.keys()) {
        const Dictionary& d = functions.subDict(name);   // an error unless `name { ... }`
        const std::string type = d.getChoice("type", {"probes", "conservation", "energy", "front"}, "function object type");
        if (!d.getOrDefault<bool>("enabled", true)) continue;
        if (type == "probes") {
            objects.push_back(std::make_unique<Probes<D>>(name, d, caseDir, startTime));
        } else if (type == "conservation") {
            objects.push_back(std::make_unique<Conservation<D>>(name, d, caseDir, startTime));
        } else if (type == "energy") {
            objects.push_back(std::make_unique<Energy<D>>(name, d, caseDir, startTime));
        } else {
            objects.push_back(std::make_unique<Front<D>>(name, d, caseDir, startTime));
        }
    }
    return objects;
}

template std::vector<std::unique_ptr<FunctionObject<2>>> makeFunctionObjects<2>(const Dictionary&, const CaseDirectory&, double);
template std::vector<std::unique_ptr<FunctionObject<3>>> makeFunctionObjects<3>(const Dictionary&, const CaseDirectory&, double);

} // namespace sph
