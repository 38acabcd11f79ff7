// Probes<D>: pressure and velocity interpolated at fixed points of the tank frame
// (controlDict `functions { name { type probes; points ((x y) ...); fields (p u); } }`).
#pragma once
#include "functionObjects/datFile.hpp"
#include "functionObjects/functionObject.hpp"
#include "functionObjects/sampleSchedule.hpp"

#include <string>
#include <vector>

namespace sph {

// Shepard-normalised interpolation from the fluid particles within 2h of each point
// (docs/theory.md "The equations as composed terms", Gamma): f(x) = sum_j f_j W(|x - r_j|) V_j / sum_j W V_j, V_j = m_j/rho_j,
// fluid particles only (wall values are extrapolations, not data). The normalisation makes a
// constant field exact also where the support is cut by a wall or the free surface, so points on
// a wall face are fine. A point with no fluid within 2h gives p = 0 and u = 0.
template <int D> struct ProbeValues {
    std::vector<double> p;
    std::vector<Vec<D>> u;
};
template <int D>
[[nodiscard]] ProbeValues<D> interpolateAtPoints(const SolverView<D>& view, const std::vector<Vec<D>>& points);

// Columns p_0 p_1 ... for `p`, ux_0 uy_0 [uz_0] ux_1 ... for `u`, in the order of `fields`.
template <int D> class Probes : public FunctionObject<D> {
public:
    Probes(std::string name, const Dictionary& dict, const CaseDirectory& caseDir, double startTime);

    [[nodiscard]] const std::string& name() const override { return name_; }
    void execute(const SolverView<D>& view) override;
    [[nodiscard]] bool runsInParallel() const override { return true; }

private:
    std::string name_;
    std::vector<Vec<D>> points_;
    std::vector<std::string> fields_;
    SampleSchedule schedule_;
    DatFile file_;
};

} // namespace sph
