#pragma once
// Neighbour index on nanoflann 1.4.3's KDTreeSingleIndexDynamicAdaptor (a logarithmic forest of
// static kd-trees, so insertion is amortised O(log^2 n)). Euclidean metric in the coordinates.
// 1.4.3 API: findNeighbors with explicit KNNResultSet / RadiusResultSet and SearchParams.
// Queries are const but use scratch buffers: one index per thread.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
// nanoflann 1.4.3 copies a partly-initialised bounding box inside its dynamic index (harmless:
// it is rebuilt before use); keep its -Wmaybe-uninitialized out of users' builds.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <nanoflann.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include "../error.hpp"
#include "neighbor_index.hpp"

namespace pcaprm {

template <class Q>
class nanoflann_index {
public:
    explicit nanoflann_index(std::size_t dim = Q::RowsAtCompileTime > 0 ? Q::RowsAtCompileTime : 0)
        : cloud_{{}, dim}, tree_(static_cast<int>(dim), cloud_,
                                 nanoflann::KDTreeSingleIndexAdaptorParams(leaf_size)) {
        if (dim == 0) throw error(errc::invalid_parameter, "nanoflann_index of dimension 0");
    }
    nanoflann_index(const nanoflann_index&) = delete;
    nanoflann_index& operator=(const nanoflann_index&) = delete;

    std::size_t add(const Q& q) {
        detail::require_query(q, cloud_.dim, "point added to the index");
        cloud_.points.push_back(q);
        const auto id = static_cast<std::uint32_t>(cloud_.points.size() - 1);
        tree_.addPoints(id, id);
        return id;
    }
    [[nodiscard]] std::size_t size() const noexcept { return cloud_.points.size(); }

    // The k nearest, sorted by (distance, id), exactly as brute_force_index: distances are
    // recomputed as (q - p).norm() and ties at the k-th distance are resolved by id (nanoflann
    // keeps whichever it met first), so the two indices agree bit for bit.
    void k_nearest(const Q& q, std::size_t k, std::vector<neighbor>& out) const {
        detail::require_query(q, cloud_.dim, "k_nearest query");
        out.clear();
        k = std::min(k, size());
        if (k == 0) return;
        const std::size_t m = std::min(k + 1, size()); // one more, to see a tie at the k-th
        knn_ids_.resize(m);
        knn_d2_.resize(m);
        nanoflann::KNNResultSet<double, std::uint32_t, std::size_t> result(m);
        result.init(knn_ids_.data(), knn_d2_.data());
        tree_.findNeighbors(result, q.data(), nanoflann::SearchParams());
        for (std::size_t i = 0; i < result.size(); ++i)
            out.push_back({knn_ids_[i], distance_to(q, knn_ids_[i])});
        detail::sort_neighbors(out);
        if (out.size() > k && !(out[k].distance > out[k - 1].distance * (1.0 + tie_slack)))
            within_radius(q, out[k - 1].distance, out); // a (near-)tie at the k-th: take all
        if (out.size() > k) out.resize(k);
    }

    // All points with (q - p).norm() <= r (inclusive), sorted by (distance, id).
    void within_radius(const Q& q, double r, std::vector<neighbor>& out) const {
        detail::require_query(q, cloud_.dim, "within_radius query");
        detail::require_radius(r);
        out.clear();
        if (size() == 0) return;
        radius_hits_.clear();
        // Search a little wider than r (nanoflann's squared sums round differently and its test
        // is strict), then keep exactly the points within r by the recomputed distance.
        const double wide = r * (1.0 + tie_slack);
        const double wide2 = std::max(wide * wide, std::numeric_limits<double>::min()); // r = 0
        nanoflann::RadiusResultSet<double, std::uint32_t> result(wide2, radius_hits_);
        tree_.findNeighbors(result, q.data(), nanoflann::SearchParams());
        for (const auto& hit : radius_hits_) {
            const double d = distance_to(q, hit.first);
            if (d <= r) out.push_back({hit.first, d});
        }
        detail::sort_neighbors(out);
    }

    // nanoflann dataset adaptor (public for nanoflann; not part of the pcaprm API).
    struct cloud {
        std::vector<Q> points;
        std::size_t dim;
        [[nodiscard]] std::size_t kdtree_get_point_count() const noexcept { return points.size(); }
        [[nodiscard]] double kdtree_get_pt(std::size_t i, std::size_t d) const noexcept {
            return points[i][static_cast<Eigen::Index>(d)];
        }
        template <class BBox>
        bool kdtree_get_bbox(BBox&) const noexcept {
            return false;
        }
    };

private:
    static constexpr std::size_t leaf_size = 10;
    static constexpr double tie_slack = 1e-9; // relative; far above the rounding of a d-term sum

    [[nodiscard]] double distance_to(const Q& q, std::size_t id) const {
        return (q - cloud_.points[id]).norm();
    }
    using metric = nanoflann::L2_Simple_Adaptor<double, cloud, double, std::uint32_t>;
    using tree = nanoflann::KDTreeSingleIndexDynamicAdaptor<
        metric, cloud, (Q::RowsAtCompileTime > 0 ? Q::RowsAtCompileTime : -1), std::uint32_t>;

    cloud cloud_;
    tree tree_;
    mutable std::vector<std::uint32_t> knn_ids_;
    mutable std::vector<double> knn_d2_;
    mutable std::vector<std::pair<std::uint32_t, double>> radius_hits_;
};

} // namespace pcaprm
