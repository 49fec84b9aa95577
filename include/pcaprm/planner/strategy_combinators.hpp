#pragma once
// Compile-time composition of goal-sampling strategies (the V_S slot of Algorithm 2). Plain value
// types: the composed strategy is one concrete type, its calls are inlined, nothing is virtual.
//
//   mixture m(pca_sampling<D>{}, my_strategy{}, 0.7);   // 70% PCA, 30% yours
//   filtered f(pca_sampling<D>{}, [](const Q& q) { return q[0] > 0.2; });
//   region_prm planner(space, checker, regions, m, params);
//
// Both parts of a mixture see every reset and every observe (each keeps its own state, e.g. the
// PCA set S); only the draw is shared out.
#include <cstddef>
#include <optional>
#include <utility>

#include "../error.hpp"
#include "../random.hpp"

namespace pcaprm {

template <class A, class B>
class mixture {
public:
    // weight_first: probability that a draw comes from the first strategy, in [0, 1].
    mixture(A first, B second, double weight_first)
        : first_(std::move(first)), second_(std::move(second)), weight_(weight_first) {
        if (!(weight_ >= 0.0 && weight_ <= 1.0))
            throw error(errc::invalid_parameter, "mixture weight must be in [0, 1]");
    }

    template <class Ctx>
    void reset(Ctx& ctx) {
        first_.reset(ctx);
        second_.reset(ctx);
    }
    template <class Ctx, random_engine Rng>
    [[nodiscard]] std::optional<typename Ctx::configuration> sample(Ctx& ctx, Rng& rng) {
        if (uniform01(rng) < weight_) {
            ++from_first_;
            return first_.sample(ctx, rng);
        }
        ++from_second_;
        return second_.sample(ctx, rng);
    }
    template <class Ctx>
    void observe(Ctx& ctx, const typename Ctx::configuration& q, bool joins_set) {
        first_.observe(ctx, q, joins_set);
        second_.observe(ctx, q, joins_set);
    }

    [[nodiscard]] const A& first() const noexcept { return first_; }
    [[nodiscard]] const B& second() const noexcept { return second_; }
    [[nodiscard]] double weight() const noexcept { return weight_; }
    // |S| of the part that keeps a PCA set (reported in plan_result::pca_set_size).
    [[nodiscard]] std::size_t set_size() const requires(
        requires(const A& a) { a.set_size(); } || requires(const B& b) { b.set_size(); }) {
        if constexpr (requires(const A& a) { a.set_size(); })
            return first_.set_size();
        else
            return second_.set_size();
    }
    // How many draws went to each part (over the strategy's lifetime).
    [[nodiscard]] std::size_t draws_first() const noexcept { return from_first_; }
    [[nodiscard]] std::size_t draws_second() const noexcept { return from_second_; }

private:
    A first_;
    B second_;
    double weight_;
    std::size_t from_first_ = 0, from_second_ = 0;
};

// Keeps only the strategy's samples that satisfy a user predicate bool(const Q&) (e.g. a task
// constraint the checker does not know). A rejected sample was still collision-checked and
// counted: the filter changes which samples become nodes, not what they cost.
template <class S, class Predicate>
class filtered {
public:
    filtered(S strategy, Predicate keep) : strategy_(std::move(strategy)), keep_(std::move(keep)) {}

    template <class Ctx>
    void reset(Ctx& ctx) {
        strategy_.reset(ctx);
    }
    template <class Ctx, random_engine Rng>
    [[nodiscard]] std::optional<typename Ctx::configuration> sample(Ctx& ctx, Rng& rng) {
        auto q = strategy_.sample(ctx, rng);
        if (q && !static_cast<bool>(keep_(*q))) {
            ++rejected_;
            return std::nullopt;
        }
        return q;
    }
    template <class Ctx>
    void observe(Ctx& ctx, const typename Ctx::configuration& q, bool joins_set) {
        strategy_.observe(ctx, q, joins_set);
    }

    [[nodiscard]] const S& strategy() const noexcept { return strategy_; }
    [[nodiscard]] std::size_t set_size() const requires requires(const S& s) { s.set_size(); }
    { return strategy_.set_size(); }
    [[nodiscard]] std::size_t rejected() const noexcept { return rejected_; }

private:
    S strategy_;
    Predicate keep_;
    std::size_t rejected_ = 0;
};

} // namespace pcaprm
