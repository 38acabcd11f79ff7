// Vorticity omega = curl u from the renormalised velocity gradient (docs/theory.md "The equations as composed terms"):
// 2D the scalar omega_z = du_y/dx - du_x/dy, 3D the vector (dw/dy - dv/dz, du/dz - dw/dx, dv/dx - du/dy).
// Used by the vorticityField utility and by the energy function object (enstrophy power).
#pragma once
#include "kernel/wendlandC2.hpp"
#include "neighbour/cellList.hpp"
#include "stage/stageFields.hpp"

#include <vector>

namespace sph {

// Components of the vorticity: 1 in 2D (omega_z), 3 in 3D.
template <int D> inline constexpr int vorticityComponents = D == 2 ? 1 : 3;

// The curl of a velocity gradient G[a][b] = d u_a / d x_b.
[[nodiscard]] inline Eigen::Matrix<double, 1, 1> curlOf(const Mat<2>& G)
{
    return Eigen::Matrix<double, 1, 1>(G(1, 0) - G(0, 1));
}
[[nodiscard]] inline Vec<3> curlOf(const Mat<3>& G)
{
    return Vec<3>(G(2, 1) - G(1, 2), G(0, 2) - G(2, 0), G(1, 0) - G(0, 1));
}

// |curl u|^2 of a velocity gradient.
template <int D> [[nodiscard]] double curlSquared(const Mat<D>& G) { return curlOf(G).squaredNorm(); }

template <int D> struct VorticityFields {
    // N x vorticityComponents<D>, row-major; walls 0.
    std::vector<double> vorticity;
    // Enstrophy density 0.5 |omega|^2 [1/s^2] per particle (walls 0): its volume integral
    // sum_i V_i 0.5 |omega_i|^2 is the enstrophy [m^d/s^2].
    std::vector<double> enstrophy;
};

// For the cell-sorted set `f` (positions, velocity, volume, kind): the renormalised velocity
// gradient of every fluid particle, neighbours (walls included) entering with f.viscousVelocity,
// then its curl. L is filled as a by-product (computeRenormalisedFields).
template <int D>
void computeVorticity(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                      const WendlandC2<D>& kernel, std::vector<Mat<D>>& L, VorticityFields<D>& out);

// The renormalised velocity gradient of an RK stage: f.velocityGradient when the model's pre-passes
// computed it, otherwise computed here into `gradient` (with `L` as work space; walls enter with
// their ghost velocity, as for the LES closure). Returns a pointer to f.size gradients.
template <int D>
const Mat<D>* stageVelocityGradient(const StageFields<D>& f, const std::vector<Vec<D>>& positions,
                                    const CellList<D>& cells, const WendlandC2<D>& kernel, std::vector<Mat<D>>& L,
                                    std::vector<Mat<D>>& gradient);

} // namespace sph
