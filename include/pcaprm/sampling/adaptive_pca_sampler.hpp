#pragma once
// Algorithm 1, PCA-based sampling, as a reusable component.
//
// Keeps the set S of collision-free samples as a running covariance; V_S = pca_box(PCA(S)) is
// recomputed lazily after S changes (an O(d^3) eigen-decomposition, no pass over S). Drawing
// from V_S concentrates samples along the directions in which free samples spread, so in a
// narrow region the box elongates with every free sample that lands in it.
//
//   adaptive_pca_sampler<11> vs(11);          // S empty
//   vs.add(goal); ...                          // free samples near the goal
//   if (vs.ready()) auto q = vs.sample(space, valid, rng);    // one checked draw from V_S
//   auto target = vs.draw(space, rng);                         // one unchecked draw (RRT-style)
//   pca_based_sampling(vs, space, valid, rng, budget);        // Algorithm 1 loop
// `valid` is any validity_predicate: a checker with is_valid(q), or a lambda bool(const Q&).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "../error.hpp"
#include "../pca/incremental_covariance.hpp"
#include "../region/pca_box.hpp"
#include "sampler.hpp"

namespace pcaprm {

template <int Dim = Eigen::Dynamic>
class adaptive_pca_sampler {
public:
    using vector = Eigen::Matrix<double, Dim, 1>;

    // min_samples: |S| before V_S is used; 0 means d (the least PCA accepts).
    // window: 0 (the paper) or the effective size of a forgetting S (incremental_covariance).
    explicit adaptive_pca_sampler(std::size_t dim = Dim == Eigen::Dynamic ? 0 : Dim,
                                  pca_box_options options = {}, std::size_t min_samples = 0,
                                  std::size_t window = 0)
        : set_(dim, window), options_(options), min_samples_(min_samples == 0 ? dim : min_samples) {
        detail::require_positive(options_.half_width_sigmas, "PCA box half_width_sigmas");
        detail::require_positive(options_.min_half_width, "PCA box min_half_width");
        if (min_samples_ < dim)
            throw error(errc::too_few_samples, "adaptive_pca_sampler min_samples " +
                                                   std::to_string(min_samples_) + " < dimension " +
                                                   std::to_string(dim));
    }

    // S <- S + {q}. V_S is recomputed before the next draw.
    void add(const vector& q) {
        set_.add(q);
        dirty_ = true;
    }
    void clear() noexcept {
        set_.clear();
        box_.reset();
        dirty_ = true;
    }

    [[nodiscard]] bool ready() const noexcept { return set_.count() >= min_samples_; }
    [[nodiscard]] std::size_t set_size() const noexcept { return set_.count(); }
    [[nodiscard]] std::size_t recomputations() const noexcept { return recomputations_; }
    [[nodiscard]] const pca_box_options& options() const noexcept { return options_; }

    // V_S for the current S. Throws too_few_samples before ready().
    [[nodiscard]] const pca_box<Dim>& box() {
        if (dirty_ || !box_) {
            box_.emplace(pca(set_), options_);
            dirty_ = false;
            ++recomputations_;
        }
        return *box_;
    }

    // One unchecked draw from V_S inside the space bounds (nothing after default_max_draws
    // out-of-bounds draws): a target for planners that want directions, not valid states
    // (RRT-style). Throws too_few_samples before ready().
    template <configuration_space Space, random_engine Rng>
    [[nodiscard]] std::optional<configuration_t<Space>> draw(const Space& space, Rng& rng) {
        return draw_in_bounds(box(), space, rng);
    }

    // One draw from V_S, tested with `valid` (any validity_predicate; the planner passes a
    // counted checker). Does not add to S: the caller decides (Algorithm 2 adds only samples in
    // R_S that joined the goal's component) and calls add(q), its feedback, for those.
    template <configuration_space Space, class Checker, random_engine Rng>
    requires validity_predicate<Checker, configuration_t<Space>>
    [[nodiscard]] std::optional<configuration_t<Space>> sample(const Space& space, Checker& valid,
                                                               Rng& rng) {
        auto q = draw(space, rng);
        if (q && check_validity(valid, *q)) return q;
        return std::nullopt;
    }

private:
    incremental_covariance<Dim> set_;
    pca_box_options options_;
    std::size_t min_samples_;
    std::optional<pca_box<Dim>> box_;
    bool dirty_ = true;
    std::size_t recomputations_ = 0;
};

// Algorithm 1 loop: draw from V_S until `budget` configurations have been checked with `valid`
// (any validity_predicate); every free draw accepted by `accept` joins S (so V_S adapts after
// each). Returns the free draws.
template <int Dim, configuration_space Space, class Checker, random_engine Rng, class Accept>
requires validity_predicate<Checker, configuration_t<Space>> std::vector<configuration_t<Space>>
pca_based_sampling(adaptive_pca_sampler<Dim>& sampler, const Space& space, Checker& valid, Rng& rng,
                   std::size_t budget, Accept&& accept) {
    if (!sampler.ready())
        throw error(errc::too_few_samples,
                    "pca_based_sampling needs an initial set S of at least d "
                    "free samples, has " +
                        std::to_string(sampler.set_size()));
    std::vector<configuration_t<Space>> free;
    std::size_t checks = 0;
    counted_checker<Checker> checker(valid, checks);
    std::size_t dry = 0;
    while (checks < budget && dry < default_max_draws) {
        const std::size_t before = checks;
        if (auto q = sampler.sample(space, checker, rng)) {
            free.push_back(*q);
            if (accept(*q)) sampler.add(*q);
        }
        dry = checks == before ? dry + 1 : 0;
    }
    return free;
}

template <int Dim, configuration_space Space, class Checker, random_engine Rng>
requires validity_predicate<Checker, configuration_t<Space>> std::vector<configuration_t<Space>>
pca_based_sampling(adaptive_pca_sampler<Dim>& sampler, const Space& space, Checker& valid, Rng& rng,
                   std::size_t budget) {
    return pca_based_sampling(sampler, space, valid, rng, budget,
                              [](const configuration_t<Space>&) { return true; });
}

} // namespace pcaprm
