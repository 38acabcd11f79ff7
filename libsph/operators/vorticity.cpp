// Vorticity and enstrophy density from the renormalised velocity gradient.
#include "operators/vorticity.hpp"

#include "operators/renormalisation.hpp"

namespace sph {

template <int D>
void computeVorticity(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                      const WendlandC2<D>& kernel, std::vector<Mat<D>>& L, VorticityFields<D>& out)
{
    constexpr int c = vorticityComponents<D>;
    std::vector<Mat<D>> gradient;
    computeRenormalisedFields<D>(f, positions, cells, kernel, L, nullptr, &gradient);
    out.vorticity.assign(f.size * c, 0.0);
    out.enstrophy.assign(f.size, 0.0);
    for (std::size_t i = 0; i < f.size; ++i) {
        if (f.kind[i] != Kind::fluid) continue;
        const auto omega = curlOf(gradient[i]);
        for (int k = 0; k < c; ++k) out.vorticity[i * c + static_cast<std::size_t>(k)] = omega[k];
        out.enstrophy[i] = 0.5 * omega.squaredNorm();
    }
}

template void computeVorticity<2>(const StageFields<2>&, const std::vector<Vec<2>>&, const CellList<2>&,
                                  const WendlandC2<2>&, std::vector<Mat<2>>&, VorticityFields<2>&);
template void computeVorticity<3>(const StageFields<3>&, const std::vector<Vec<3>>&, const CellList<3>&,
                                  const WendlandC2<3>&, std::vector<Mat<3>>&, VorticityFields<3>&);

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
