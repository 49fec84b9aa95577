#pragma once
// Concept: a nearest-neighbour index over the roadmap's configurations. Ids are insertion
// indices (0, 1, 2, ...), which are also the roadmap's vertex descriptors. Results are sorted by
// increasing distance. nanoflann_index is the default; brute_force_index is the reference in
// tests and the choice for non-Euclidean metrics.
#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <string>
#include <vector>

#include "../error.hpp"

namespace pcaprm {

struct neighbor {
    std::size_t id;
    double distance;
    friend bool operator==(const neighbor&, const neighbor&) = default;
};

// The contract both indices keep (tests/test_neighbors.cpp checks them against each other):
//  * add and every query refuse a point of the wrong dimension, with NaN / Inf, or with a
//    coordinate above max_index_coordinate = 1e150 in magnitude (squared distances of such points
//    overflow, and the two indices would then disagree) (pcaprm::error);
//  * within_radius is inclusive (distance <= r); r < 0 or NaN is an error, r = +inf means all;
//  * results are sorted by (distance, id).
template <class N, class Q>
concept neighbor_index = requires(N& n, const N& cn, const Q& q, std::size_t k, double r,
                                  std::vector<neighbor>& out) {
    { n.add(q) } -> std::same_as<std::size_t>;
    { cn.size() } -> std::convertible_to<std::size_t>;
    cn.k_nearest(q, k, out);     // the k nearest (fewer if the index is smaller)
    cn.within_radius(q, r, out); // all with distance <= r
};

inline constexpr double max_index_coordinate = 1e150;

namespace detail {
template <class Q>
void require_query(const Q& q, std::size_t dim, const char* what) {
    require_dimension(q, static_cast<long>(dim), what);
    require_finite(q, what);
    if (q.size() > 0 && !(q.cwiseAbs().maxCoeff() <= max_index_coordinate))
        throw error(errc::out_of_bounds, std::string(what) +
                                             " has a coordinate above 1e150 in magnitude "
                                             "(squared distances would overflow)");
}
inline void require_radius(double r) {
    if (std::isnan(r) || r < 0.0)
        throw error(errc::non_positive_radius,
                    "within_radius needs r >= 0, got " +
                        (std::isnan(r) ? std::string("NaN") : std::to_string(r)));
}
inline void sort_neighbors(std::vector<neighbor>& out) {
    std::sort(out.begin(), out.end(), [](const neighbor& a, const neighbor& b) {
        return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
    });
}
} // namespace detail
} // namespace pcaprm
