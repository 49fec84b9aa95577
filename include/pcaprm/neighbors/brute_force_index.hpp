#pragma once
// Linear-scan neighbour index under any distance: the reference for nanoflann in tests, and the
// index for spaces whose metric is not Euclidean in the coordinates.
#include <algorithm>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "neighbor_index.hpp"

namespace pcaprm {

struct euclidean_distance {
    template <class Q>
    [[nodiscard]] double operator()(const Q& a, const Q& b) const noexcept {
        return (a - b).norm();
    }
};

template <class Q, class Distance = euclidean_distance>
class brute_force_index {
public:
    explicit brute_force_index(std::size_t /*dim*/ = 0, Distance d = {})
        : distance_(std::move(d)) {}

    std::size_t add(const Q& q) {
        points_.push_back(q);
        return points_.size() - 1;
    }
    [[nodiscard]] std::size_t size() const noexcept { return points_.size(); }

    void k_nearest(const Q& q, std::size_t k, std::vector<neighbor>& out) const {
        all_sorted(q, out);
        if (out.size() > k) out.resize(k);
    }
    void within_radius(const Q& q, double r, std::vector<neighbor>& out) const {
        all_sorted(q, out);
        out.erase(
            std::find_if(out.begin(), out.end(), [r](const neighbor& n) { return n.distance > r; }),
            out.end());
    }

private:
    void all_sorted(const Q& q, std::vector<neighbor>& out) const {
        out.clear();
        for (std::size_t i = 0; i < points_.size(); ++i)
            out.push_back({i, distance_(q, points_[i])});
        std::stable_sort(out.begin(), out.end(), [](const neighbor& a, const neighbor& b) {
            return a.distance < b.distance;
        });
    }

    Distance distance_;
    std::vector<Q> points_;
};

static_assert(neighbor_index<brute_force_index<Eigen::Vector2d>, Eigen::Vector2d>);

} // namespace pcaprm
