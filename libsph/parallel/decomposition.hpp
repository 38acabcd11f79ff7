// The split of the domain over the ranks (docs/parallel.md): recursive coordinate bisection on
// particle weights. The domain box is cut across its longest axis where the weight on either side
// is in proportion to the ranks given to it, then each side again, until every rank has a box.
// The boxes tile the domain; owner(x) is the rank whose box holds x (by the cuts, so every point
// has one owner, points beyond the domain included).
#pragma once
#include "core/vec.hpp"
#include "parallel/communicator.hpp"

#include <array>
#include <vector>

namespace sph {

template <int D> struct Box {
    Vec<D> lo = Vec<D>::Zero(), hi = Vec<D>::Zero();
};

template <int D> class Decomposition {
public:
    // One rank, the whole domain.
    Decomposition(const Box<D>& domain, const std::array<bool, D>& periodic);

    // The bisection of `domain` over comm's ranks by the particles at `positions` (this rank's),
    // each with its weight (the same positions and weights give the same boxes on any rank count's
    // split of them). Collective; every rank returns the same decomposition.
    static Decomposition bisect(const Communicator& comm, const Box<D>& domain, const std::array<bool, D>& periodic,
                                const std::vector<Vec<D>>& positions, const std::vector<double>& weights);

    [[nodiscard]] int ranks() const { return static_cast<int>(boxes_.size()); }
    [[nodiscard]] const Box<D>& box(int rank) const { return boxes_[static_cast<std::size_t>(rank)]; }
    [[nodiscard]] const Box<D>& domain() const { return domain_; }
    [[nodiscard]] int owner(const Vec<D>& x) const;
    // The distance from x to rank's box, the nearest periodic image on periodic axes.
    [[nodiscard]] double distance(const Vec<D>& x, int rank) const;
    // The ranks other than `self` whose box lies closer than `width` to x (out is overwritten).
    void ranksNear(const Vec<D>& x, double width, int self, std::vector<int>& out) const;

private:
    struct Node {
        int axis = -1;       // -1: a leaf, the box of `rank`
        double cut = 0.0;    // x[axis] < cut: left
        int left = -1, right = -1;
        int rank = 0;
    };
    Decomposition() = default;
    Box<D> domain_;
    std::array<bool, D> periodic_{};
    std::vector<Node> nodes_;
    std::vector<Box<D>> boxes_;

    template <int E> friend struct BisectionBuilder;
};

// max / mean of the weights per rank (1: balanced), from each rank's own total.
[[nodiscard]] double imbalance(const Communicator& comm, double localWeight);

} // namespace sph
