// ParticleSet<D>: the particles as arrays of fields (structure of arrays), plus optional
// named output fields. Indices are local and may be reordered; `id` is the stable identity.
#pragma once
#include "core/caseDescription.hpp"
#include "core/vec.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sph {

enum class Kind : std::uint8_t { fluid = 0, wall = 1 };

template <int D> struct ParticleSet {
    static constexpr int dimension = D;

    std::vector<Vec<D>> position;
    std::vector<Vec<D>> velocity;
    std::vector<double> density;
    std::vector<double> pressure;
    std::vector<double> mass;
    std::vector<Kind> kind;
    std::vector<std::int64_t> id;

    // Optional fields (freeSurface, normal, eddyViscosity, vorticity, ...), written when present.
    std::map<std::string, std::vector<double>> scalarFields;
    std::map<std::string, std::vector<Vec<D>>> vectorFields;

    [[nodiscard]] std::size_t size() const { return position.size(); }

    void resize(std::size_t n)
    {
        position.resize(n, Vec<D>::Zero());
        velocity.resize(n, Vec<D>::Zero());
        density.resize(n, 0.0);
        pressure.resize(n, 0.0);
        mass.resize(n, 0.0);
        kind.resize(n, Kind::fluid);
        id.resize(n, 0);
        for (auto& [name, f] : scalarFields) f.resize(n, 0.0);
        for (auto& [name, f] : vectorFields) f.resize(n, Vec<D>::Zero());
    }

    void reserve(std::size_t n)
    {
        position.reserve(n);
        velocity.reserve(n);
        density.reserve(n);
        pressure.reserve(n);
        mass.reserve(n);
        kind.reserve(n);
        id.reserve(n);
    }

    // Appends one particle with the given fields; returns its index.
    std::size_t add(const Vec<D>& r, const Vec<D>& u, double rho, double p, double m, Kind k)
    {
        position.push_back(r);
        velocity.push_back(u);
        density.push_back(rho);
        pressure.push_back(p);
        mass.push_back(m);
        kind.push_back(k);
        id.push_back(static_cast<std::int64_t>(id.size()));
        for (auto& [name, f] : scalarFields) f.push_back(0.0);
        for (auto& [name, f] : vectorFields) f.push_back(Vec<D>::Zero());
        return size() - 1;
    }

    [[nodiscard]] std::size_t count(Kind k) const
    {
        std::size_t n = 0;
        for (Kind x : kind) n += (x == k);
        return n;
    }
};

// What a particle file says about the state besides the particles.
struct StateInfo {
    double time = 0.0;
    std::int64_t step = 0;
    int dimension = 2;
    double dx = 0.0;
    std::string model;
    std::string version;
    // The state of a tank motion that has one (sdof): attributes tankDisplacement, tankVelocity
    // and the fluid force of the last RK stage (the next wall filling's acceleration comes from
    // it), so that a restart repeats the straight run exactly.
    bool hasTankState = false;
    double tankDisplacement = 0.0, tankVelocity = 0.0, tankFluidForce = 0.0;
    // What the case is (caseSetup writes it, sphFoam copies it); absent in a file written before
    // time folders described their case.
    std::optional<CaseDescription> description;
};

} // namespace sph
