// Function objects: things the solver runs after every step (controlDict `functions`), each
// writing a time series postProcessing/<name>/<startTime>/<name>.dat. Each runs only when listed.
#pragma once
#include "solver/solverView.hpp"
#include "solver/stageObserver.hpp"

#include <memory>
#include <string>
#include <vector>

namespace sph {

class Dictionary;
class CaseDirectory;

template <int D> class FunctionObject {
public:
    virtual ~FunctionObject() = default;
    [[nodiscard]] virtual const std::string& name() const = 0;
    // Called once with the start state and then after every step; an object with a
    // `writeInterval` samples when the time has passed its next sampling time.
    virtual void execute(const SolverView<D>& view) = 0;
    // An object that integrates over the RK stages (energy) returns itself; the run registers
    // it with the solver. Others: null, and the solver's stages pay nothing for them.
    [[nodiscard]] virtual StageObserver<D>* stageObserver() { return nullptr; }
    // Whether it gives the serial run's values on several ranks (docs/parallel.md); a parallel
    // run refuses the others.
    [[nodiscard]] virtual bool runsInParallel() const { return false; }
};

// Builds the objects of the `functions` sub-dictionary of system/controlDict (absent: none).
// Unknown types: "unknown function object type 'x' in system/controlDict line N; valid types are: (...)".
template <int D>
[[nodiscard]] std::vector<std::unique_ptr<FunctionObject<D>>>
makeFunctionObjects(const Dictionary& controlDict, const CaseDirectory& caseDir, double startTime);

} // namespace sph
