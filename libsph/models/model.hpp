// Model<D, Terms...>: a model is a composition of terms, chosen once per run. Its pair loop
// is one fold over exactly these terms (architecture.md, models/pairLoop.hpp). On request (the
// energy budget only) the same terms are evaluated part by part.
#pragma once
#include "kernel/wendlandC2.hpp"
#include "models/pairLoop.hpp"
#include "models/subgridLaws.hpp"
#include "neighbour/cellList.hpp"
#include "stage/energyRole.hpp"
#include "stage/needs.hpp"
#include "stage/shiftingSettings.hpp"
#include "stage/stageFields.hpp"

#include <cmath>
#include <cstddef>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace sph {

template <int D> class ModelBase {
public:
    virtual ~ModelBase() = default;
    [[nodiscard]] virtual const std::string& name() const = 0;
    [[nodiscard]] virtual Needs needs() const = 0;
    // Sets out.dudt[i] and out.drhodt[i] of every fluid particle i (walls untouched) from the
    // model's terms; the body force is added by the caller.
    virtual void rates(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                       const WendlandC2<D>& kernel, Rates<D>& out) const = 0;

    // Energy diagnostics (docs/theory.md "Discrete energy balance"; run only by an `energy` function object): the
    // model's terms as energy parts (stage/energyRole.hpp), whose rates add up to rates().
    [[nodiscard]] virtual std::vector<EnergyPart> energyParts() const = 0;
    // out (resized to energyParts().size(), each to f.size) gets each part's rates, fluid
    // particles only: those of ratesWithParts, with the same stage fields as rates().
    virtual void partRates(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                           const WendlandC2<D>& kernel, std::vector<Rates<D>>& out) const = 0;
    // rates() (bit for bit) and each part's rates from one neighbour pass (the solver's stage
    // when an observer wants the parts: the energy budget does not walk again, and changes no run).
    virtual void ratesWithParts(const StageFields<D>& f, const std::vector<Vec<D>>& positions,
                                const CellList<D>& cells, const WendlandC2<D>& kernel, Rates<D>& out,
                                std::vector<Rates<D>>& parts) const = 0;

    // The constants of the per-particle pre-passes the model's needs ask for.
    struct Constants {
        double eddyViscosityScale2 = 0.0;   // (C l)^2 of nu_T = (C l)^2 x the law's strain measure (Needs::eddyViscosity)
        EddyViscosityLaw eddyViscosityLaw = EddyViscosityLaw::smagorinsky;
        double diffusivityScale2 = 0.0;     // (Cdelta l)^2 of delta_i (Needs::adaptiveDiffusivity)
        double diffusivityMax = 0.0;        // delta_i <= this [m^2/s] when > 0
        ShiftingSettings shifting;          // Needs::shifting
        // Largest decay rate of the model's explicit numerical diffusion [1/s] (0: none), for the
        // time step's diffusion limit (time/timeStep.hpp): the Riemann terms.
        double diffusionRate = 0.0;
        // The model's settings as sphFoam prints them in its start lines, one line each.
        std::vector<std::string> settingLines;
    };
    [[nodiscard]] const Constants& constants() const { return constants_; }
    Constants& constants() { return constants_; }

private:
    Constants constants_;
};

template <int D, class... Terms> class Model final : public ModelBase<D> {
    using Parts = decltype(std::tuple_cat(energyPartsOf(std::declval<const Terms&>())...));

public:
    explicit Model(std::string name, Terms... terms)
        : name_(std::move(name)), terms_(std::move(terms)...),
          parts_(std::apply([](const Terms&... t) { return std::tuple_cat(energyPartsOf(t)...); }, terms_))
    {
    }

    [[nodiscard]] const std::string& name() const override { return name_; }
    [[nodiscard]] Needs needs() const override { return (Needs::none | ... | Terms::needs); }

    void rates(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
               const WendlandC2<D>& kernel, Rates<D>& out) const override
    {
        foldPairs<D>(terms_, f, positions, cells, kernel, out, std::index_sequence_for<Terms...>{});
    }

    [[nodiscard]] std::vector<EnergyPart> energyParts() const override
    {
        return partList(std::make_index_sequence<std::tuple_size_v<Parts>>{});
    }

    void partRates(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                   const WendlandC2<D>& kernel, std::vector<Rates<D>>& out) const override
    {
        Rates<D> rates;
        rates.resize(f.size);
        ratesWithParts(f, positions, cells, kernel, rates, out);
    }

    void ratesWithParts(const StageFields<D>& f, const std::vector<Vec<D>>& positions, const CellList<D>& cells,
                        const WendlandC2<D>& kernel, Rates<D>& out, std::vector<Rates<D>>& parts) const override
    {
        parts.resize(std::tuple_size_v<Parts>);
        for (Rates<D>& r : parts)
            if (r.dudt.size() != f.size) r.resize(f.size);
        foldPairsWithParts<D>(terms_, parts_, f, positions, cells, kernel, out, parts.data(),
                              std::index_sequence_for<Terms...>{});
    }

private:
    template <std::size_t... I> static std::vector<EnergyPart> partList(std::index_sequence<I...>)
    {
        return {EnergyPart{energyNameOf<std::tuple_element_t<I, Parts>>(),
                           energyRoleOf<std::tuple_element_t<I, Parts>>()}...};
    }

    std::string name_;
    std::tuple<Terms...> terms_;
    Parts parts_;
};

} // namespace sph
