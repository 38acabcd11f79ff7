// Vorticity from the renormalised velocity gradient (numerics.md sections 2, 10):
// omega_i = curl u_i with (grad u)_i[a][b] = d u_a / d x_b; in 2D the scalar d u_y/dx - d u_x/dy.
// (A vorticity operator may also come with the vorticityField utility; dedupe on merge.)
#pragma once
#include "core/vec.hpp"
#include "kernel/wendlandC2.hpp"
#include "models/stageFields.hpp"
#include "neighbour/cellList.hpp"

#include <vector>

namespace sph {

// |curl u|^2 of the velocity gradient G.
template <int D> [[nodiscard]] double curlSquared(const Mat<D>& G)
{
    if constexpr (D == 2) {
        const double w = G(1, 0) - G(0, 1);
        return w * w;
    } else {
        const Vec<3> w(G(2, 1) - G(1, 2), G(0, 2) - G(2, 0), G(1, 0) - G(0, 1));
        return w.squaredNorm();
    }
}

// The renormalised velocity gradient of the stage: f.velocityGradient when the model's pre-passes
// computed it, otherwise computed here into `gradient` (with `L` as work space; walls enter with
// their no-slip velocity, as for the LES closure). Returns a pointer to f.size gradients.
template <int D>
const Mat<D>* stageVelocityGradient(const StageFields<D>& f, const std::vector<Vec<D>>& positions,
                                    const CellList<D>& cells, const WendlandC2<D>& kernel, std::vector<Mat<D>>& L,
                                    std::vector<Mat<D>>& gradient);

} // namespace sph
