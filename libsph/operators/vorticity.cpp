// The stage velocity gradient for the vorticity (operators/vorticity.hpp).
#include "operators/vorticity.hpp"

#include "operators/renormalisation.hpp"

namespace sph {

template <int D>
const Mat<D>* stageVelocityGradient(const StageFields<D>& f, const std::vector<Vec<D>>& positions,
                                    const CellList<D>& cells, const WendlandC2<D>& kernel, std::vector<Mat<D>>& L,
                                    std::vector<Mat<D>>& gradient)
{
    if (f.velocityGradient) return f.velocityGradient;
    computeRenormalisedFields<D>(f, positions, cells, kernel, L, nullptr, &gradient);
    return gradient.data();
}

template const Mat<2>* stageVelocityGradient<2>(const StageFields<2>&, const std::vector<Vec<2>>&, const CellList<2>&,
                                                const WendlandC2<2>&, std::vector<Mat<2>>&, std::vector<Mat<2>>&);
template const Mat<3>* stageVelocityGradient<3>(const StageFields<3>&, const std::vector<Vec<3>>&, const CellList<3>&,
                                                const WendlandC2<3>&, std::vector<Mat<3>>&, std::vector<Mat<3>>&);

} // namespace sph
