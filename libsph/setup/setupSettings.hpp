// system/caseSetupDict: dimension, spacing, the tank interior, walls or periodic axes,
// and the fluid regions with their initial velocity and pressure.
#pragma once
#include "core/vec.hpp"
#include "dictionary/dictionary.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sph {

// An initial field component: a constant or an expression of x, y, z (muparser syntax).
struct FieldExpression {
    std::string text;   // as written; a number is an expression too
    int line = 0;
};

template <int D> struct RegionSpec {
    enum class Shape { box, ball };   // ball: circle in 2D, sphere in 3D
    std::string name;
    int line = 0;
    Shape shape = Shape::box;
    Vec<D> min = Vec<D>::Zero(), max = Vec<D>::Zero();  // box
    Vec<D> centre = Vec<D>::Zero();                     // ball
    double radius = 0.0;
    std::array<FieldExpression, D> velocity{};          // default "0"
    bool hydrostatic = false;
    FieldExpression pressure{"0", 0};

    [[nodiscard]] bool contains(const Vec<D>& r) const;
    // The point of the region furthest against gravity (hydrostatic depth is measured from it).
    [[nodiscard]] double top(const Vec<D>& up) const;
};

template <int D> struct SetupSettings {
    std::string file = "system/caseSetupDict";
    double dx = 0.0;
    Vec<D> domainMin = Vec<D>::Zero(), domainMax = Vec<D>::Zero();
    bool walls = false;
    int wallLayersSetting = 0;   // 0 = auto: enough for the kernel support 2h
    std::array<bool, D> periodic{};
    std::vector<RegionSpec<D>> regions;
    // `perturbation { amplitude A; seed S; }`: every fluid particle moved from its lattice node by
    // up to A dx along each axis (uniform, from S): one member of an ensemble of runs. 0: none.
    double perturbation = 0.0;
    std::uint64_t perturbationSeed = 1;
};

[[nodiscard]] const std::vector<std::string>& setupSettingsKeys();

// Only `dimension`, needed to choose D before the rest is read.
[[nodiscard]] int readSetupDimension(const Dictionary& dict);

// Checks keys, types and geometry (dx > 0, a non-empty domain, regions inside it, no walls
// on periodic axes); messages name file and line.
template <int D> [[nodiscard]] SetupSettings<D> readSetupSettings(const Dictionary& dict);

} // namespace sph
