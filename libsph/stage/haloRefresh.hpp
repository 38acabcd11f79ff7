// The halo copies of a parallel run (docs/parallel.md) take their owners' values of per-particle
// arrays: a pass whose results its neighbours read calls it on those results, so that a copy at the
// halo's edge (whose own neighbours are missing) shows its owner's value. The solver's ranks
// implement it; a serial run passes none.
#pragma once
#include <cstddef>
#include <initializer_list>
#include <vector>

namespace sph {

// One per-particle array: an element of `bytes` bytes per local particle (trivially copyable).
struct HaloArray {
    void* values = nullptr;
    std::size_t bytes = 0;
};

class HaloRefresh {
public:
    virtual ~HaloRefresh() = default;
    // Every array in one round of messages. Collective.
    virtual void refresh(std::initializer_list<HaloArray> arrays) const = 0;
    template <class... T> void operator()(std::vector<T>&... values) const
    {
        refresh({HaloArray{values.data(), sizeof(T)}...});
    }
};

} // namespace sph
