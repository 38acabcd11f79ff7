// Recursive coordinate bisection (decomposition.hpp).
#include "parallel/decomposition.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

template <int D>
Decomposition<D>::Decomposition(const Box<D>& domain, const std::array<bool, D>& periodic)
    : domain_(domain), periodic_(periodic), nodes_(1), boxes_(1, domain)
{
}

template <int D> struct BisectionBuilder {
    const Communicator& comm;
    const std::vector<Vec<D>>& positions;
    const std::vector<double>& weights;
    Decomposition<D>& out;

    // The node of ranks [first, first + count) over box b; returns its index. `all` holds the
    // local particles inside b (their indices), so that each level scans only its own.
    int build(const Box<D>& b, int first, int count, const std::vector<std::size_t>& all)
    {
        const int index = static_cast<int>(out.nodes_.size());
        out.nodes_.emplace_back();
        if (count == 1) {
            out.nodes_[std::size_t(index)].rank = first;
            out.boxes_[std::size_t(first)] = b;
            return index;
        }
        int axis = 0;
        for (int a = 1; a < D; ++a)
            if (b.hi[a] - b.lo[a] > b.hi[axis] - b.lo[axis]) axis = a;
        const int leftRanks = count / 2;
        double local = 0.0;
        for (std::size_t i : all) local += weights[i];
        const double total = comm.sum(local);
        const double target = total * leftRanks / count;
        // Bisection of the cut: the global weight below it against the target.
        double lo = b.lo[axis], hi = b.hi[axis];
        for (int iteration = 0; iteration < 52 && hi - lo > 1e-12 * (b.hi[axis] - b.lo[axis]); ++iteration) {
            const double mid = 0.5 * (lo + hi);
            double below = 0.0;
            for (std::size_t i : all)
                if (positions[i][axis] < mid) below += weights[i];
            const double globalBelow = comm.sum(below);
            if (globalBelow == target) {
                lo = hi = mid;
                break;
            }
            (globalBelow < target ? lo : hi) = mid;
        }
        const double cut = 0.5 * (lo + hi);
        Box<D> left = b, right = b;
        left.hi[axis] = cut;
        right.lo[axis] = cut;
        std::vector<std::size_t> inLeft, inRight;
        for (std::size_t i : all) (positions[i][axis] < cut ? inLeft : inRight).push_back(i);
        const int l = build(left, first, leftRanks, inLeft);
        const int r = build(right, first + leftRanks, count - leftRanks, inRight);
        Node& node = out.nodes_[std::size_t(index)];
        node.axis = axis;
        node.cut = cut;
        node.left = l;
        node.right = r;
        return index;
    }
    using Node = typename Decomposition<D>::Node;
};

template <int D>
Decomposition<D> Decomposition<D>::bisect(const Communicator& comm, const Box<D>& domain,
                                          const std::array<bool, D>& periodic, const std::vector<Vec<D>>& positions,
                                          const std::vector<double>& weights)
{
    if (positions.size() != weights.size())
        throw Error("Decomposition: " + std::to_string(positions.size()) + " positions and " +
                    std::to_string(weights.size()) + " weights");
    for (int a = 0; a < D; ++a)
        if (!(domain.hi[a] > domain.lo[a])) throw Error("Decomposition: the domain box is empty along an axis");
    Decomposition d;
    d.domain_ = domain;
    d.periodic_ = periodic;
    d.boxes_.assign(std::size_t(comm.size()), domain);
    std::vector<std::size_t> all(positions.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    BisectionBuilder<D>{comm, positions, weights, d}.build(domain, 0, comm.size(), all);
    // owner() follows the cuts, so the outermost boxes take the points beyond the domain; their
    // stored boxes stay the domain's part, to which distances are measured.
    return d;
}

template <int D> int Decomposition<D>::owner(const Vec<D>& x) const
{
    int k = 0;
    while (nodes_[std::size_t(k)].axis >= 0) {
        const Node& n = nodes_[std::size_t(k)];
        k = x[n.axis] < n.cut ? n.left : n.right;
    }
    return nodes_[std::size_t(k)].rank;
}

template <int D> double Decomposition<D>::distance(const Vec<D>& x, int rank) const
{
    const Box<D>& b = boxes_[std::size_t(rank)];
    double d2 = 0.0;
    for (int a = 0; a < D; ++a) {
        auto gap = [&](double y) { return std::max({b.lo[a] - y, 0.0, y - b.hi[a]}); };
        double g = gap(x[a]);
        if (periodic_[a]) {
            const double L = domain_.hi[a] - domain_.lo[a];
            g = std::min({g, gap(x[a] - L), gap(x[a] + L)});
        }
        d2 += g * g;
    }
    return std::sqrt(d2);
}

template <int D> void Decomposition<D>::ranksNear(const Vec<D>& x, double width, int self, std::vector<int>& out) const
{
    out.clear();
    for (int r = 0; r < ranks(); ++r)
        if (r != self && distance(x, r) < width) out.push_back(r);
}

double imbalance(const Communicator& comm, double localWeight)
{
    // One round: every rank's weight, the largest and the sum (in rank order) from them.
    const std::vector<double> weights = comm.allGather(std::vector<double>{localWeight});
    double largest = weights.front(), total = 0.0;
    for (double w : weights) {
        largest = std::max(largest, w);
        total += w;
    }
    return total > 0.0 ? largest * comm.size() / total : 1.0;
}

template class Decomposition<2>;
template class Decomposition<3>;

} // namespace sph
