// CaseDescription: what a case is, stored in every time folder's particles.h5 (case-format.md,
// "The case description"): caseSetup writes it into 0/, sphFoam copies it into every folder it
// writes, and the solver and the utilities read the case from it, never from caseSetup's input
// dictionary. Axes past the dimension are unused (zero, false).
#pragma once
#include "core/vec.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <string>

namespace sph {

struct CaseDescription {
    // The layout of these attributes; a reader refuses a file of another (or no) format.
    static constexpr int currentFormat = 1;

    int format = currentFormat;
    int dimension = 2;
    double dx = 0.0;
    double hdx = 0.0;                        // h / dx the wall layers were built for
    std::array<double, 3> domainMin{}, domainMax{};   // the tank's interior (the wall faces)
    std::array<bool, 3> periodic{};
    int wallLayers = 0;                      // 0: no walls
    // Faces with wall particles behind them, in the order of wallFaceNames (xMin xMax yMin ...).
    std::array<bool, 6> wallFaces{};
    // The reference lengths of the energy budget's dE: the tank length L along the first
    // horizontal axis, its width W (1 m in 2D), the fluid height H above the floor. NaN when
    // the set-up does not give them (H needs box regions).
    double tankLength = NAN, tankWidth = NAN, fluidHeight = NAN;

    [[nodiscard]] bool walls() const { return wallLayers > 0; }
    template <int D> [[nodiscard]] Vec<D> lo() const { return Vec<D>(Eigen::Map<const Vec<D>>(domainMin.data())); }
    template <int D> [[nodiscard]] Vec<D> hi() const { return Vec<D>(Eigen::Map<const Vec<D>>(domainMax.data())); }
    template <int D> [[nodiscard]] std::array<bool, D> periodicAxes() const
    {
        std::array<bool, D> p{};
        for (int a = 0; a < D; ++a) p[static_cast<std::size_t>(a)] = periodic[static_cast<std::size_t>(a)];
        return p;
    }
};

// The first difference between the geometry of two descriptions ("dx 0.01 against 0.02",
// "the domain", ...), empty when they describe the same case. The reference lengths are not
// compared (they follow from the same geometry).
[[nodiscard]] std::string geometryDifference(const CaseDescription& a, const CaseDescription& b);

// The description a particle file carries; an sph::Error naming `file` and the fix when it has
// none (a folder written before time folders described their case).
[[nodiscard]] const CaseDescription& requireCaseDescription(const std::optional<CaseDescription>& description,
                                                            const std::string& file);

} // namespace sph
