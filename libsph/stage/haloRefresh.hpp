// The halo copies of a parallel run (docs/parallel.md) take their owners' values of one per-particle
// array: a pass whose results its neighbours read calls it on those results, so that a copy at the
// halo's edge (whose own neighbours are missing) shows its owner's value. The solver's ranks
// implement it; a serial run passes none.
#pragma once
#include <cstddef>
#include <vector>

namespace sph {

class HaloRefresh {
public:
    virtual ~HaloRefresh() = default;
    // values: one element of `bytes` bytes per local particle (trivially copyable). Collective.
    virtual void refresh(void* values, std::size_t bytes) const = 0;
    template <class T> void operator()(std::vector<T>& values) const { refresh(values.data(), sizeof(T)); }
};

} // namespace sph
