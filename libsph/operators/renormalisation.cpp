// Renormalisation matrix and renormalised gradients (docs/theory.md "The equations as composed terms").
#include "operators/renormalisation.hpp"

#include <Eigen/LU>

#include <cmath>
#include <type_traits>

namespace sph {

namespace {

template <int D> Mat<D> inverseOrIdentity(const Mat<D>& M)
{
    const double det = M.determinant();
    return std::abs(det) > renormalisationDeterminantFloor && std::isfinite(det) ? Mat<D>(M.inverse())
                                                                                  : Mat<D>::Identity();
}

// The sums of one particle in renormalisationPass.
template <int D> struct Sums {
    Mat<D> M = Mat<D>::Zero();
    Vec<D> rho = Vec<D>::Zero();
    Mat<D> u = Mat<D>::Zero();
    Vec<D> shift = Vec<D>::Zero();
    double wallGamma = 0.0;
};

// One neighbour pass: M_i and, as asked, the raw sums of the density gradient
// sum_j (rho_j - rho_i) grad_i W_ij V_j and of the velocity gradient
// sum_j (u_j - u_i) (grad_i W_ij V_j)^T (walls with their ghost velocity, boundary/wallVelocity.hpp), then L applied;
// and the shift's sums (operators/shiftingVelocity.hpp).
template <int D, bool withDensity, bool withVelocity, bool withShift>
void renormalisationPass(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                         const WendlandC2<D>& kernel, std::vector<Mat<D>>& L, std::vector<Vec<D>>* densityGradient,
                         std::vector<Mat<D>>* velocityGradient, const ShiftWeight* shiftWeight, ShiftSums<D>* shift)
{
    L.resize(f.size);
    if constexpr (withDensity) densityGradient->resize(f.size);
    if constexpr (withVelocity) velocityGradient->resize(f.size);
    if constexpr (withShift) {
        shift->sum.resize(f.size);
        shift->wallGamma.resize(f.size);
    }
    const auto n = static_cast<std::ptrdiff_t>(f.size);
    const double support2 = kernel.supportSquared();
    const ShiftWeight weight = withShift ? *shiftWeight : ShiftWeight{};
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        const auto i = static_cast<std::size_t>(k);
        if (f.kind[i] != Kind::fluid) {
            L[i].setIdentity();
            if constexpr (withDensity) (*densityGradient)[i].setZero();
            if constexpr (withVelocity) (*velocityGradient)[i].setZero();
            if constexpr (withShift) {
                shift->sum[i].setZero();
                shift->wallGamma[i] = 0.0;
            }
            continue;
        }
        const Sums<D> sums = cells.foldNeighbours(
            i, positions, Sums<D>{},
            [i, f, support2, kernel, weight](Sums<D>& s, std::size_t j, const Vec<D>& rij, double r2) {
                if (r2 >= support2 || j == i) return;
                const double r = std::sqrt(r2);
                const double gradientFactor = kernel.gradientFactor(r);
                const Vec<D> gradWV = (f.volume[j] * gradientFactor) * rij;
                if constexpr (withShift)
                    addShiftPair<D>(f, j, rij, kernel.value(r), gradientFactor, weight, s.shift, s.wallGamma);
                s.M.noalias() -= gradWV * rij.transpose();   // (x_j - x_i) = -r_ij
                if constexpr (withDensity) s.rho += (f.density[j] - f.density[i]) * gradWV;
                if constexpr (withVelocity)
                    s.u.noalias() += (f.viscousVelocity[j] - f.viscousVelocity[i]) * gradWV.transpose();
            });
        const Mat<D>& M = sums.M;
        const Vec<D>& rhoSum = sums.rho;
        const Mat<D>& uSum = sums.u;
        const Vec<D>& shiftSum = sums.shift;
        const double wallGamma = sums.wallGamma;
        L[i] = inverseOrIdentity<D>(M);
        if constexpr (withDensity) (*densityGradient)[i] = L[i] * rhoSum;
        if constexpr (withVelocity) (*velocityGradient)[i] = uSum * L[i].transpose();
        if constexpr (withShift) {
            shift->sum[i] = shiftSum;
            shift->wallGamma[i] = wallGamma;
        }
    }
}

} // namespace

template <int D>
void computeRenormalisation(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                            const WendlandC2<D>& kernel, std::vector<Mat<D>>& L)
{
    renormalisationPass<D, false, false, false>(f, positions, cells, kernel, L, nullptr, nullptr, nullptr, nullptr);
}

template <int D>
void computeRenormalisedGradient(const StageFields<D>& f, const double* field, const std::vector<Vec<D>>& positions,
                                 const CellList<D>& cells, const WendlandC2<D>& kernel, std::vector<Mat<D>>& L,
                                 std::vector<Vec<D>>& gradient)
{
    // The fused pass reads the density through the stage fields; any other field goes through a copy.
    StageFields<D> g = f;
    g.density = field;
    renormalisationPass<D, true, false, false>(g, positions, cells, kernel, L, &gradient, nullptr, nullptr, nullptr);
}

template <int D>
void computeRenormalisedFields(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                               const WendlandC2<D>& kernel, std::vector<Mat<D>>& L,
                               std::vector<Vec<D>>* densityGradient, std::vector<Mat<D>>* velocityGradient,
                               const ShiftWeight* shiftWeight, ShiftSums<D>* shift)
{
    // The pass compiled for exactly what is asked (no per-pair test of what to sum).
    const auto run = [&](auto density, auto velocity, auto withShift) {
        renormalisationPass<D, decltype(density)::value, decltype(velocity)::value, decltype(withShift)::value>(
            f, positions, cells, kernel, L, densityGradient, velocityGradient, shiftWeight, shift);
    };
    const auto withVelocity = [&](auto density, auto velocity) {
        if (shift) run(density, velocity, std::true_type{});
        else run(density, velocity, std::false_type{});
    };
    const auto withDensity = [&](auto density) {
        if (velocityGradient) withVelocity(density, std::true_type{});
        else withVelocity(density, std::false_type{});
    };
    if (densityGradient) withDensity(std::true_type{});
    else withDensity(std::false_type{});
}

template void computeRenormalisation<2>(const StageFields<2>&, const std::vector<Vec<2>>&, const CellList<2>&,
                                        const WendlandC2<2>&, std::vector<Mat<2>>&);
template void computeRenormalisation<3>(const StageFields<3>&, const std::vector<Vec<3>>&, const CellList<3>&,
                                        const WendlandC2<3>&, std::vector<Mat<3>>&);
template void computeRenormalisedGradient<2>(const StageFields<2>&, const double*, const std::vector<Vec<2>>&,
                                             const CellList<2>&, const WendlandC2<2>&, std::vector<Mat<2>>&,
                                             std::vector<Vec<2>>&);
template void computeRenormalisedGradient<3>(const StageFields<3>&, const double*, const std::vector<Vec<3>>&,
                                             const CellList<3>&, const WendlandC2<3>&, std::vector<Mat<3>>&,
                                             std::vector<Vec<3>>&);
template void computeRenormalisedFields<2>(const StageFields<2>&, const std::vector<Vec<2>>&, const CellList<2>&,
                                           const WendlandC2<2>&, std::vector<Mat<2>>&, std::vector<Vec<2>>*,
                                           std::vector<Mat<2>>*, const ShiftWeight*, ShiftSums<2>*);
template void computeRenormalisedFields<3>(const StageFields<3>&, const std::vector<Vec<3>>&, const CellList<3>&,
                                           const WendlandC2<3>&, std::vector<Mat<3>>&, std::vector<Vec<3>>*,
                                           std::vector<Mat<3>>*, const ShiftWeight*, ShiftSums<3>*);

} // namespace sph
