// Free-surface detection (docs/theory.md "Free-surface flags and the order in time", Marrone et al. 2010): eigenvalue thresholds, normals,
// scan ("umbrella") test, band and inner set.
#include "operators/freeSurface.hpp"

#include "core/error.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <string>

namespace sph {

namespace {

// Smallest eigenvalue of the symmetric part of M (closed form for fixed 2x2 / 3x3).
template <int D> double minEigenvalue(const Mat<D>& M)
{
    const Mat<D> S = 0.5 * (M + M.transpose());
    Eigen::SelfAdjointEigenSolver<Mat<D>> solver;
    solver.computeDirect(S, Eigen::EigenvaluesOnly);
    return solver.eigenvalues()[0]; // increasing order
}

// Section 6 step 3: true if a fluid neighbour j != i lies in the umbrella above i, T = r_i + h n_i
// (boundaries included, up to freeSurfaceScanTieTolerance):
//   (A)   |r_ji| >= sqrt(2) h  and  |r_j - T| < h
//   (B)   |r_ji| <  sqrt(2) h  and  |n.(r_j - T)| + |tau.(r_j - T)| < h      (2D, tau = (n_y, -n_x))
//   (B3D) |r_ji| <  sqrt(2) h  and  angle(n, r_ji) < pi/4                    (3D)
template <int D>
bool umbrellaCovered(std::size_t i, const Vec<D>& n, const StageFields<D>& f,
                     const std::vector<Vec<D>>& positions, const CellList<D>& cells, double h,
                     double support2)
{
    bool covered = false;
    const double near2 = 2.0 * h * h; // (sqrt(2) h)^2
    const double reach = h * (1.0 + freeSurfaceScanTieTolerance);
    const double reach2 = reach * reach;
    const double cos2 = 0.5 * (1.0 - 2.0 * freeSurfaceScanTieTolerance); // cos^2(pi/4), widened
    const Vec<D> hn = h * n;
    cells.forEachNeighbour(i, positions, [&](std::size_t j, const Vec<D>& rij, double r2) {
        if (covered || r2 >= support2 || j == i || f.kind[j] != Kind::fluid) return;
        const Vec<D> d = -rij - hn; // r_j - T, with r_ji = -r_ij
        if (r2 >= near2) {
            covered = d.squaredNorm() < reach2; // (A)
        } else if constexpr (D == 2) {
            covered = std::abs(n.dot(d)) + std::abs(n[1] * d[0] - n[0] * d[1]) < reach; // (B)
        } else {
            const double c = -n.dot(rij);           // n . r_ji
            covered = c > 0.0 && c * c > cos2 * r2; // (B3D)
        }
    });
    return covered;
}

// The sums of pass 1 for one particle.
template <int D> struct Sums {
    Mat<D> M = Mat<D>::Zero();
    Vec<D> sumGradW = Vec<D>::Zero();
    double gamma = 0.0;
};

} // namespace

template <int D>
void detectFreeSurface(const StageFields<D>& f, const std::vector<Vec<D>>& positions,
                       const CellList<D>& cells, const WendlandC2<D>& kernel, const std::vector<Mat<D>>& L,
                       FreeSurfaceFields<D>& out, const HaloRefresh* halo)
{
    if (L.size() != f.size || positions.size() != f.size) {
        throw Error("detectFreeSurface: " + std::to_string(f.size) + " particles but " +
                    std::to_string(L.size()) + " renormalisation matrices and " +
                    std::to_string(positions.size()) + " positions");
    }
    const std::size_t size = f.size;
    out.lambda.resize(size);
    out.normal.resize(size);
    out.surface.resize(size);
    out.band.resize(size);
    out.inner.resize(size);
    out.gamma.resize(size);
    const auto n = static_cast<std::ptrdiff_t>(size);
    const double support2 = kernel.supportSquared();
    const double h = kernel.h();

    // Pass 1: lambda_i, Gamma_i and n_i (walls count as neighbours), then steps 1-3.
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        const auto i = static_cast<std::size_t>(k);
        if (f.kind[i] != Kind::fluid) {
            out.lambda[i] = 1.0;
            out.normal[i].setZero();
            out.surface[i] = 0;
            out.gamma[i] = 1.0;
            continue;
        }
        // j = i is kept: it adds W(0) V_i to Gamma and nothing to M or the gradient sum (r_ii = 0).
        const Sums<D> sums = cells.foldNeighbours(
            i, positions, Sums<D>{},
            [volume = f.volume, support2, kernel](Sums<D>& s, std::size_t j, const Vec<D>& rij, double r2) {
                if (r2 >= support2) return;
                const double r = std::sqrt(r2);
                const double vj = volume[j];
                s.gamma += kernel.value(r) * vj;
                const Vec<D> gradWV = (vj * kernel.gradientFactor(r)) * rij;
                s.sumGradW += gradWV;
                s.M.noalias() -= gradWV * rij.transpose(); // (x_j - x_i) = -r_ij, section 2
            });
        const Mat<D>& M = sums.M;
        const Vec<D>& sumGradW = sums.sumGradW;
        const double gamma = sums.gamma;
        const double lambda = minEigenvalue<D>(M);
        const Vec<D> nu = -(L[i] * sumGradW); // section 6 step 2: points outward
        const double norm = nu.norm();
        const bool hasNormal = norm * h > freeSurfaceNormalFloor && std::isfinite(norm);
        out.lambda[i] = lambda;
        out.gamma[i] = gamma;
        out.normal[i] = hasNormal ? Vec<D>(nu / norm) : Vec<D>::Zero();

        bool surface = false;
        if (!(lambda > freeSurfaceLambdaSurface)) {
            surface = true; // splash / isolated particle (NaN too)
        } else if (lambda <= freeSurfaceLambdaInterior) {
            surface = !hasNormal || !umbrellaCovered<D>(i, out.normal[i], f, positions, cells, h, support2);
        }
        out.surface[i] = surface ? 1 : 0;
    }

    // Pass 2 (step 4): band = not surface with a surface particle within 2h; inner = the rest with
    // Gamma_i >= 0.95. Reads the surface flags of pass 1 only (a parallel run's halo copies take
    // their owners' flags first).
    if (halo) (*halo)(out.surface);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        const auto i = static_cast<std::size_t>(k);
        if (f.kind[i] != Kind::fluid || out.surface[i]) {
            out.band[i] = 0;
            out.inner[i] = 0;
            continue;
        }
        bool nearSurface = false;
        cells.forEachNeighbour(i, positions, [&](std::size_t j, const Vec<D>&, double r2) {
            nearSurface = nearSurface || (r2 < support2 && out.surface[j] != 0);
        });
        out.band[i] = nearSurface ? 1 : 0;
        out.inner[i] = !nearSurface && out.gamma[i] >= freeSurfaceInnerGamma ? 1 : 0;
    }
}

template void detectFreeSurface<2>(const StageFields<2>&, const std::vector<Vec<2>>&, const CellList<2>&,
                                   const WendlandC2<2>&, const std::vector<Mat<2>>&, FreeSurfaceFields<2>&,
                                   const HaloRefresh*);
template void detectFreeSurface<3>(const StageFields<3>&, const std::vector<Vec<3>>&, const CellList<3>&,
                                   const WendlandC2<3>&, const std::vector<Mat<3>>&, FreeSurfaceFields<3>&,
                                   const HaloRefresh*);

} // namespace sph
