#pragma once
// Neighbour index on nanoflann 1.4.3's KDTreeSingleIndexDynamicAdaptor (a logarithmic forest of
// static kd-trees, so insertion is amortised O(log^2 n)). Euclidean metric in the coordinates.
// 1.4.3 API: findNeighbors with explicit KNNResultSet / RadiusResultSet and SearchParams.
// Queries are const but use scratch buffers: one index per thread.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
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
        detail::require_dimension(q, static_cast<long>(cloud_.dim), "point added to the index");
        cloud_.points.push_back(q);
        const auto id = static_cast<std::uint32_t>(cloud_.points.size() - 1);
        tree_.addPoints(id, id);
        return id;
    }
    [[nodiscard]] std::size_t size() const noexcept { return cloud_.points.size(); }

    void k_nearest(const Q& q, std::size_t k, std::vector<neighbor>& out) const {
        out.clear();
        k = std::min(k, size());
        if (k == 0) return;
        knn_ids_.resize(k);
        knn_d2_.resize(k);
        nanoflann::KNNResultSet<double, std::uint32_t, std::size_t> result(k);
        result.init(knn_ids_.data(), knn_d2_.data());
        tree_.findNeighbors(result, q.data(), nanoflann::SearchParams());
        for (std::size_t i = 0; i < result.size(); ++i)
            out.push_back({knn_ids_[i], std::sqrt(knn_d2_[i])});
    }

    void within_radius(const Q& q, double r, std::vector<neighbor>& out) const {
        out.clear();
        if (size() == 0) return;
        radius_hits_.clear();
        nanoflann::RadiusResultSet<double, std::uint32_t> result(r * r, radius_hits_);
        tree_.findNeighbors(result, q.data(), nanoflann::SearchParams());
        for (const auto& [id, d2] : radius_hits_)
            out.push_back({id, std::sqrt(d2)});
        // The dynamic index searches several trees: merge their results into one order.
        std::sort(out.begin(), out.end(), [](const neighbor& a, const neighbor& b) {
            return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
        });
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
