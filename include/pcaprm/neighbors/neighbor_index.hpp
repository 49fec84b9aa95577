#pragma once
// Concept: a nearest-neighbour index over the roadmap's configurations. Ids are insertion
// indices (0, 1, 2, ...), which are also the roadmap's vertex descriptors. Results are sorted by
// increasing distance. nanoflann_index is the default; brute_force_index is the reference in
// tests and the choice for non-Euclidean metrics.
#include <concepts>
#include <cstddef>
#include <vector>

namespace pcaprm {

struct neighbor {
    std::size_t id;
    double distance;
    friend bool operator==(const neighbor&, const neighbor&) = default;
};

template <class N, class Q>
concept neighbor_index = requires(N& n, const N& cn, const Q& q, std::size_t k, double r,
                                  std::vector<neighbor>& out) {
    { n.add(q) } -> std::same_as<std::size_t>;
    { cn.size() } -> std::convertible_to<std::size_t>;
    cn.k_nearest(q, k, out);     // the k nearest (fewer if the index is smaller)
    cn.within_radius(q, r, out); // all with distance <= r
};

} // namespace pcaprm
