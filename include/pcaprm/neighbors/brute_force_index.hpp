#pragma once
// Linear-scan neighbour index under any distance: the reference for nanoflann in tests, and the
// index for spaces whose metric is not Euclidean in the coordinates.
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "../error.hpp"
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
    // dim 0 (the default for dynamic-size Q): taken from the first point added.
    explicit brute_force_index(std::size_t dim = Q::RowsAtCompileTime > 0 ? Q::RowsAtCompileTime
                                                                          : 0,
                               Distance d = {})
        : distance_(std::move(d)), dim_(dim) {
        if (Q::RowsAtCompileTime > 0 && dim != static_cast<std::size_t>(Q::RowsAtCompileTime))
            throw error(errc::dimension_mismatch, "brute_force_index(" + std::to_string(dim) +
                                                      ") for points of dimension " +
                                                      std::to_string(Q::RowsAtCompileTime));
    }

    std::size_t add(const Q& q) {
        if (dim_ == 0) {
            if (q.size() == 0)
                throw error(errc::dimension_mismatch, "0-D point added to the index");
            dim_ = static_cast<std::size_t>(q.size());
        }
        detail::require_query(q, dim_, "point added to the index");
        points_.push_back(q);
        return points_.size() - 1;
    }
    [[nodiscard]] std::size_t size() const noexcept { return points_.size(); }

    void k_nearest(const Q& q, std::size_t k, std::vector<neighbor>& out) const {
        check(q, "k_nearest query");
        all_sorted(q, out);
        if (out.size() > k) out.resize(k);
    }
    void within_radius(const Q& q, double r, std::vector<neighbor>& out) const {
        check(q, "within_radius query");
        detail::require_radius(r);
        all_sorted(q, out);
        out.erase(
            std::find_if(out.begin(), out.end(), [r](const neighbor& n) { return n.distance > r; }),
            out.end());
    }

private:
    void check(const Q& q, const char* what) const {
        if (dim_ == 0) { // nothing added yet: only finiteness can be checked
            detail::require_finite(q, what);
            return;
        }
        detail::require_query(q, dim_, what);
    }
    void all_sorted(const Q& q, std::vector<neighbor>& out) const {
        out.clear();
        for (std::size_t i = 0; i < points_.size(); ++i)
            out.push_back({i, distance_(q, points_[i])});
        detail::sort_neighbors(out);
    }

    Distance distance_;
    std::size_t dim_;
    std::vector<Q> points_;
};

static_assert(neighbor_index<brute_force_index<Eigen::Vector2d>, Eigen::Vector2d>);

} // namespace pcaprm
