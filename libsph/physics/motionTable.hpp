// A measured tank motion z(t) from a two-column file (t z), interpolated by a natural cubic
// spline: z, dz/dt and d2z/dt2 are continuous (the acceleration is piecewise linear), so the
// body force g - a_tank(t) has no jumps. Outside the table's time range it is an error.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace sph {

class MotionTable {
public:
    // times strictly increasing, at least 2 points. source names the data in error messages.
    MotionTable(std::vector<double> times, std::vector<double> values, std::string source);

    [[nodiscard]] double displacement(double t) const;
    [[nodiscard]] double velocity(double t) const;
    [[nodiscard]] double acceleration(double t) const;
    [[nodiscard]] double lastTime() const { return t_.back(); }

private:
    [[nodiscard]] std::size_t interval(double t) const;   // k with t_k <= t <= t_k+1; throws outside
    std::vector<double> t_, z_, m_;   // m_: second derivatives at the knots
    std::string source_;
};

// Reads `t z` rows ('#' and '//' comments, blank lines skipped); throws sph::Error naming the
// file and line for a missing file, a malformed row, or times not strictly increasing.
[[nodiscard]] MotionTable readMotionTable(const std::filesystem::path& file);

} // namespace sph
