// Front<D>: how far the fluid reaches along a direction, e.g. the surge front of a dam break
// (Martin & Moyce) (controlDict `functions { name { type front; direction (1 0); } }`).
#pragma once
#include "functionObjects/datFile.hpp"
#include "functionObjects/functionObject.hpp"
#include "functionObjects/sampleSchedule.hpp"

#include <string>

namespace sph {

// front = max over fluid particles of r.e (e = the unit direction); frontConnected = the same over
// fluid particles with at least `minNeighbours` other fluid particles within 2h, which leaves out
// isolated spray ahead of the front. Either is 0 when no particle qualifies.
struct FrontPosition {
    double front = 0.0;
    double connected = 0.0;
};
template <int D>
[[nodiscard]] FrontPosition frontPosition(const SolverView<D>& view, const Vec<D>& unitDirection,
                                          int minNeighbours = 3);

// Columns front frontConnected [m], positions of particle centres.
template <int D> class Front : public FunctionObject<D> {
public:
    Front(std::string name, const Dictionary& dict, const CaseDirectory& caseDir, double startTime);

    [[nodiscard]] const std::string& name() const override { return name_; }
    void execute(const SolverView<D>& view) override;
    [[nodiscard]] bool runsInParallel() const override { return true; }

private:
    std::string name_;
    Vec<D> direction_;
    SampleSchedule schedule_;
    DatFile file_;
};

} // namespace sph
