#pragma once
// Concept: a configuration space.
//
// Smallest model (see box_space.hpp for the real one):
//   struct line { using configuration = Eigen::Matrix<double,1,1>;
//     static constexpr int dimension = 1;
//     std::size_t dim() const; configuration lower() const; configuration upper() const;
//     double distance(const configuration&, const configuration&) const;
//     configuration interpolate(const configuration&, const configuration&, double) const; };
#include <concepts>
#include <cstddef>

#include <Eigen/Core>

namespace pcaprm {

// The configuration is an Eigen column vector of doubles, fixed-size or dynamic.
template <class Q>
concept eigen_vector = std::derived_from<Q, Eigen::MatrixBase<Q>> && Q::ColsAtCompileTime == 1 &&
                       std::same_as<typename Q::Scalar, double>;

template <class S>
concept configuration_space = requires {
    typename S::configuration;
}
&&eigen_vector<typename S::configuration>&& requires(const S& s, const typename S::configuration& a,
                                                     const typename S::configuration& b, double t) {
    // Compile-time dimension (Eigen::Dynamic if only known at run time).
    { S::dimension } -> std::convertible_to<int>;
    { s.dim() } -> std::convertible_to<std::size_t>;
    { s.lower() } -> std::convertible_to<typename S::configuration>;
    { s.upper() } -> std::convertible_to<typename S::configuration>;
    { s.distance(a, b) } -> std::convertible_to<double>;
    { s.interpolate(a, b, t) } -> std::convertible_to<typename S::configuration>;
};

template <configuration_space S>
using configuration_t = typename S::configuration;

// True when q is inside the space's box bounds (every configuration space here is bounded).
template <configuration_space S>
[[nodiscard]] bool in_bounds(const S& s, const configuration_t<S>& q) noexcept {
    return (q.array() >= s.lower().array()).all() && (q.array() <= s.upper().array()).all();
}

} // namespace pcaprm
