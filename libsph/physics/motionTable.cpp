// Natural cubic spline of a measured motion (motionTable.hpp).
#include "physics/motionTable.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace sph {

MotionTable::MotionTable(std::vector<double> times, std::vector<double> values, std::string source)
    : t_(std::move(times)), z_(std::move(values)), source_(std::move(source))
{
    const std::size_t n = t_.size();
    if (n < 2 || z_.size() != n) throw Error(source_ + ": a motion table needs at least 2 rows of 't z'");
    for (std::size_t k = 1; k < n; ++k)
        if (!(t_[k] > t_[k - 1]))
            throw Error(source_ + ": times must increase strictly (row " + std::to_string(k + 1) + ")");
    // Natural spline: m_0 = m_{n-1} = 0; tridiagonal system for the inner second derivatives.
    m_.assign(n, 0.0);
    if (n < 3) return;
    std::vector<double> diag(n, 0.0), rhs(n, 0.0), upper(n, 0.0);
    for (std::size_t k = 1; k + 1 < n; ++k) {
        const double h0 = t_[k] - t_[k - 1], h1 = t_[k + 1] - t_[k];
        diag[k] = 2.0 * (h0 + h1);
        upper[k] = h1;
        rhs[k] = 6.0 * ((z_[k + 1] - z_[k]) / h1 - (z_[k] - z_[k - 1]) / h0);
        if (k > 1) {   // eliminate the lower entry h0 with the previous row
            const double factor = h0 / diag[k - 1];
            diag[k] -= factor * upper[k - 1];
            rhs[k] -= factor * rhs[k - 1];
        }
    }
    for (std::size_t k = n - 2; k >= 1; --k) {
        m_[k] = (rhs[k] - upper[k] * m_[k + 1]) / diag[k];
        if (k == 1) break;
    }
}

std::size_t MotionTable::interval(double t) const
{
    const double span = t_.back() - t_.front();
    const double slack = 1e-12 * std::max(1.0, span);
    if (!(t >= t_.front() - slack && t <= t_.back() + slack)) {
        std::ostringstream os;
        os << source_ << ": time " << t << " s is outside the table (" << t_.front() << " to " << t_.back() << " s)";
        throw Error(os.str());
    }
    const auto it = std::upper_bound(t_.begin(), t_.end(), t);
    const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - t_.begin() - 1, 0));
    return std::min(k, t_.size() - 2);
}

// On [t_k, t_k+1] with h = t_k+1 - t_k, a = (t_k+1 - t)/h, b = (t - t_k)/h:
// z = a z_k + b z_k+1 + ((a^3 - a) m_k + (b^3 - b) m_k+1) h^2 / 6.
double MotionTable::displacement(double t) const
{
    const std::size_t k = interval(t);
    const double h = t_[k + 1] - t_[k];
    const double a = (t_[k + 1] - t) / h, b = (t - t_[k]) / h;
    return a * z_[k] + b * z_[k + 1] + ((a * a * a - a) * m_[k] + (b * b * b - b) * m_[k + 1]) * h * h / 6.0;
}

double MotionTable::velocity(double t) const
{
    const std::size_t k = interval(t);
    const double h = t_[k + 1] - t_[k];
    const double a = (t_[k + 1] - t) / h, b = (t - t_[k]) / h;
    return (z_[k + 1] - z_[k]) / h + ((1.0 - 3.0 * a * a) * m_[k] + (3.0 * b * b - 1.0) * m_[k + 1]) * h / 6.0;
}

double MotionTable::acceleration(double t) const
{
    const std::size_t k = interval(t);
    const double h = t_[k + 1] - t_[k];
    const double a = (t_[k + 1] - t) / h, b = (t - t_[k]) / h;
    return a * m_[k] + b * m_[k + 1];
}

MotionTable readMotionTable(const std::filesystem::path& file)
{
    std::ifstream in(file);
    if (!in) throw Error(file.string() + ": cannot open the motion table (constant/motionProperties, table { file ...; })");
    std::vector<double> t, z;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        const auto comment = std::min(line.find('#'), line.find("//"));
        if (comment != std::string::npos) line.erase(comment);
        std::istringstream row(line);
        double a = 0.0, b = 0.0;
        if (!(row >> a)) {
            std::string rest;
            if (std::istringstream(line) >> rest)
                throw Error(file.string() + " line " + std::to_string(number) + ": expected 't z', found '" + rest + "'");
            continue;   // blank or comment
        }
        std::string extra;
        if (!(row >> b) || (row >> extra) || !std::isfinite(a) || !std::isfinite(b))
            throw Error(file.string() + " line " + std::to_string(number) + ": expected two numbers 't z'");
        if (!t.empty() && !(a > t.back()))
            throw Error(file.string() + " line " + std::to_string(number) + ": time " + std::to_string(a) +
                        " does not increase");
        t.push_back(a);
        z.push_back(b);
    }
    return MotionTable(std::move(t), std::move(z), file.string());
}

} // namespace sph
