#pragma once
// Concept: a state validity (collision) checker, and the counting wrapper the planners use.
//
// Smallest model:
//   struct free_everywhere { bool is_valid(const Eigen::Vector2d&) { return true; } };
// is_valid may be non-const (FCL-based checkers update object transforms in place); planners
// take the checker by reference and never share one across threads.
#include <concepts>
#include <cstddef>

namespace pcaprm {

template <class C, class Q>
concept state_validity_checker = requires(C& c, const Q& q) {
    { c.is_valid(q) } -> std::convertible_to<bool>;
};

// What a sampler accepts to test a configuration: a state_validity_checker, or any callable
// bool(const Q&) (a lambda, OMPL's SpaceInformation::isValid wrapped, ...). Counting is the
// caller's business: wrap the predicate in counted_checker to count (the planner does).
template <class C, class Q>
concept validity_predicate = state_validity_checker<C, Q> || requires(C& c, const Q& q) {
    { c(q) } -> std::convertible_to<bool>;
};

template <class Q, validity_predicate<Q> C>
[[nodiscard]] bool check_validity(C& c, const Q& q) {
    if constexpr (state_validity_checker<C, Q>)
        return static_cast<bool>(c.is_valid(q));
    else
        return static_cast<bool>(c(q));
}

// Forwards to a checker and counts the calls: the paper's "Samples" metric is the number of
// configurations collision-checked by the samplers, kept apart from the checks motion validation
// does.
template <class Checker>
class counted_checker {
public:
    counted_checker(Checker& checker, std::size_t& counter) noexcept
        : checker_(&checker), counter_(&counter) {}

    template <class Q>
    requires validity_predicate<Checker, Q>
    [[nodiscard]] bool is_valid(const Q& q) {
        ++*counter_;
        return check_validity(*checker_, q);
    }

    [[nodiscard]] std::size_t count() const noexcept { return *counter_; }
    [[nodiscard]] Checker& underlying() noexcept { return *checker_; }

private:
    Checker* checker_;
    std::size_t* counter_;
};

} // namespace pcaprm
