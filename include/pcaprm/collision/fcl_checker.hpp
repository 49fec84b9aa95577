#pragma once
// A state validity checker on FCL 0.7 for any kinematic model that yields one rigid transform per
// link. The robot is a list of primitive shapes attached to links, the world a static list of
// primitive obstacles, and self-collision a list of link pairs. is_valid(c) is the hot path:
//
//   1. model.link_frames(c, frames); the pair that collided last time is tried first, with only
//      its shapes placed; then the world pose and world AABB of every robot shape;
//   2. broad phase: each robot shape's AABB, most distal link first (hands and tools hit things
//      first), queries a static AABB tree over the obstacles' world AABBs (built once, with the
//      checker; fcl_detail::static_aabb_tree), which yields only the obstacles whose AABBs
//      overlap it; then the self pairs;
//   3. a pair reaches the narrow phase only if its AABBs overlap and its bounding capsules (exact
//      for capsules, containing for boxes and cylinders) intersect; first collision returns
//      false. The narrow phase is fcl::collide, or with narrow_phase::analytic the closed-form
//      tests and GJK of narrow_phase.hpp (a mesh as its bounding box). Before FCL, a pair with a
//      mesh goes through the sphere tier (covering_spheres.hpp: trees of spheres that contain
//      each shape; no leaf touching proves the pair apart): FCL only where spheres touch.
//
// The broad phase only skips pairs whose AABBs do not overlap, which step 3 would refuse anyway,
// so the verdict is the one of testing every pair (is_valid_brute_force, kept for tests and
// benchmarks): far obstacles cost a few node tests, not a pair test each.
//
// Geometry (std::shared_ptr<fcl::CollisionGeometryd>) is built once and shared by copies, so a
// copy per thread is cheap; so is the broad phase's tree (immutable). A copy owns its frames,
// counters and last-hit memo. The check itself
// does not allocate, except inside FCL: its generic GJK path (pairs other than box-box and
// sphere-*) news two small support objects per call, and a colliding box-box pair fills a contact
// vector; the filters keep those calls to the few pairs that are really close.

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "../geometry/bounds.hpp"
#include "../geometry/covering_spheres.hpp"
#include "../geometry/narrow_phase.hpp"
#include "../geometry/shapes.hpp"
#include "../robots/motion_bound.hpp"
#include "../robots/robot.hpp"
#include "settings.hpp"
#include "sphere_batch.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "../error.hpp"

namespace pcaprm::collision {

// The model concept (robots/robot.hpp): what the checker needs of a robot.
using robots::link_count_of;
using robots::link_model;

namespace fcl_detail {

[[nodiscard]] inline std::shared_ptr<fcl::CollisionGeometryd>
make_geometry(const geometry::primitive& p) {
    const auto& s = p.size;
    if (!s.allFinite())
        throw error(errc::not_finite,
                    "collision shape '" + std::string(p.name) + "' has a NaN or Inf size");
    if (s.minCoeff() < 0.0)
        throw error(errc::non_positive_radius,
                    "collision shape '" + std::string(p.name) + "' has a negative size");
    // A NaN in a rotation made every bound NaN: the shape was never tested.
    if (!p.pose.linear().allFinite())
        throw error(errc::not_finite,
                    "collision shape '" + std::string(p.name) + "' has a NaN or Inf rotation");
    // The readers' bound (geometry_bounds.hpp): beyond it the filters' squares lose meaning. A
    // mesh: its vertices, as the mesh readers check them.
    const bool sized = p.kind == geometry::shape_kind::mesh
                           ? !p.mesh || (geometry::within_geometry_bounds(p.mesh->lower()) &&
                                         geometry::within_geometry_bounds(p.mesh->upper()))
                           : geometry::within_geometry_bounds(s);
    if (!sized || !geometry::within_geometry_bounds(p.pose.translation()))
        throw error(errc::out_of_bounds, "collision shape '" + std::string(p.name) +
                                             "' has a size or position above 1e6 m");
    switch (p.kind) {
    case geometry::shape_kind::box:
        return std::make_shared<fcl::Boxd>(s.x(), s.y(), s.z());
    case geometry::shape_kind::capsule:
        return std::make_shared<fcl::Capsuled>(s.x(), s.y());
    case geometry::shape_kind::cylinder:
        return std::make_shared<fcl::Cylinderd>(s.x(), s.y());
    case geometry::shape_kind::sphere:
        return std::make_shared<fcl::Sphered>(s.x());
    case geometry::shape_kind::mesh: {
        if (!p.mesh)
            throw error(errc::invalid_parameter,
                        "collision shape '" + std::string(p.name) + "' has no triangles");
        auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        std::vector<fcl::Triangle> tris;
        tris.reserve(p.mesh->triangles.size());
        for (const auto& t : p.mesh->triangles)
            tris.emplace_back(t[0], t[1], t[2]);
        bvh->beginModel(static_cast<int>(tris.size()), static_cast<int>(p.mesh->vertices.size()));
        bvh->addSubModel(p.mesh->vertices, tris);
        bvh->endModel();
        return bvh;
    }
    }
    throw error(errc::invalid_parameter,
                "collision shape '" + std::string(p.name) + "' has an unknown kind");
}

// A placed shape with its conservative bounds: world AABB and a bounding capsule (segment p0-p1,
// radius r) that contains the shape.
struct placed {
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    geometry::shape_kind kind = geometry::shape_kind::sphere;
    Eigen::Vector3d size = Eigen::Vector3d::Zero();
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
    Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p1 = Eigen::Vector3d::Zero();
    double r = 0.0;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero(); // a mesh's bounds centre (local)
    // A mesh: its local bounding box in the world (size `size`), the analytic filter's solid.
    Eigen::Isometry3d box_tf = Eigen::Isometry3d::Identity();
    // Local bounding capsule: half-segment along local axis `axis`, radius r (set once).
    int axis = 2;
    double half = 0.0;
    // A mesh: its distinct vertices (shape frame), whose hull the clearance bounds use.
    std::shared_ptr<const std::vector<Eigen::Vector3d>> points;
    // Its covering spheres (covering_spheres.hpp), placed lazily at tf.
    geometry::placed_cover spheres;

    void init_bounds() noexcept {
        const auto& s = size;
        switch (kind) {
        case geometry::shape_kind::box:
        case geometry::shape_kind::mesh: { // a mesh: its local bounding box
            const Eigen::Vector3d h = 0.5 * s;
            Eigen::Index i = 0;
            h.maxCoeff(&i);
            axis = static_cast<int>(i);
            half = h(i);
            const double a = h((i + 1) % 3), b = h((i + 2) % 3);
            r = std::sqrt(a * a + b * b);
            break;
        }
        case geometry::shape_kind::capsule:
        case geometry::shape_kind::cylinder:
            axis = 2;
            half = 0.5 * s.y();
            r = s.x();
            break;
        case geometry::shape_kind::sphere:
            axis = 2;
            half = 0.0;
            r = s.x();
            break;
        }
    }

    // A mesh: a capsule around its vertices through the box's centre along one of its axes,
    // with the radius of the farthest vertex from that axis and the half-length the farthest
    // along it needs; the axis of the smallest volume, if it is smaller than the box's capsule.
    // The capsule is convex, so it holds the triangles too.
    void fit_mesh_capsule(const std::vector<Eigen::Vector3d>& vertices) noexcept {
        if (vertices.empty()) return;
        const auto volume = [](double rad, double h) {
            return rad * rad * (2.0 * h + 4.0 / 3.0 * rad);
        };
        double best = volume(r, half);
        for (int k = 0; k < 3; ++k) {
            double r2 = 0.0;
            for (const auto& v : vertices) {
                Eigen::Vector3d d = v - offset;
                d(k) = 0.0;
                r2 = std::max(r2, d.squaredNorm());
            }
            const double fr = std::sqrt(r2) * (1.0 + 1e-12) + 1e-12; // rounding: stay outside
            double fh = 0.0;
            for (const auto& v : vertices) {
                Eigen::Vector3d d = v - offset;
                const double t = std::abs(d(k));
                d(k) = 0.0;
                fh = std::max(fh, t - std::sqrt(std::max(0.0, fr * fr - d.squaredNorm())));
            }
            fh = fh * (1.0 + 1e-12) + 1e-12;
            if (volume(fr, fh) < best) {
                best = volume(fr, fh);
                axis = k;
                r = fr;
                half = fh;
            }
        }
    }

    void update_bounds() noexcept {
        const Eigen::Matrix3d& R = tf.linear();
        const Eigen::Vector3d c =
            kind == geometry::shape_kind::mesh ? tf * offset : tf.translation();
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        switch (kind) {
        case geometry::shape_kind::box:
        case geometry::shape_kind::mesh:
            e = R.cwiseAbs() * (0.5 * size);
            break;
        case geometry::shape_kind::capsule:
            e = R.col(2).cwiseAbs() * (0.5 * size.y()) + Eigen::Vector3d::Constant(size.x());
            break;
        case geometry::shape_kind::cylinder: {
            const Eigen::Vector3d a = R.col(2);
            for (int k = 0; k < 3; ++k)
                e(k) = std::abs(a(k)) * 0.5 * size.y() +
                       size.x() * std::sqrt(std::max(0.0, 1.0 - a(k) * a(k)));
            break;
        }
        case geometry::shape_kind::sphere:
            e = Eigen::Vector3d::Constant(size.x());
            break;
        }
        lo = c - e;
        hi = c + e;
        const Eigen::Vector3d d = R.col(axis) * half;
        p0 = c - d;
        p1 = c + d;
        if (kind == geometry::shape_kind::mesh) {
            box_tf.linear() = R;
            box_tf.translation() = c;
        }
    }
};

[[nodiscard]] inline bool aabb_overlap(const placed& a, const placed& b) noexcept {
    return (a.lo.array() <= b.hi.array()).all() && (b.lo.array() <= a.hi.array()).all();
}

// Lower bound of the distance between the AABBs (0 if they overlap).
[[nodiscard]] inline double aabb_gap(const placed& a, const placed& b) noexcept {
    const Eigen::Vector3d g = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0);
    return g.norm();
}

// Squared distance between segments (narrow_phase.hpp).
using geometry::narrow::segment_distance2;

// The sphere tier of a pair with a mesh (covering_spheres.hpp): true when the covering spheres,
// grown by gap, prove a and b more than gap apart (a primitive other side as its exact solid).
[[nodiscard]] inline bool spheres_apart(placed& a, placed& b, double gap = 0.0) {
    if (a.kind != geometry::shape_kind::mesh)
        return geometry::spheres_apart(b.spheres, b.tf,
                                       geometry::narrow::solid{a.kind, a.size, a.tf}, gap);
    if (b.kind != geometry::shape_kind::mesh)
        return geometry::spheres_apart(a.spheres, a.tf,
                                       geometry::narrow::solid{b.kind, b.size, b.tf}, gap);
    return geometry::spheres_apart(a.spheres, a.tf, b.spheres, b.tf, gap);
}

// The cheap, conservative part of a pair test: false means "certainly apart".
[[nodiscard]] inline bool may_touch(const placed& a, const placed& b) noexcept {
    if (!aabb_overlap(a, b)) return false;
    const double rr = a.r + b.r;
    return segment_distance2(a.p0, a.p1, b.p0, b.p1) <= rr * rr;
}

// A static bounding volume hierarchy over a fixed list of AABBs (the obstacles' world boxes), in
// one flat array: built once by splitting at the middle of the boxes' centres along their longest
// axis (at the median when that leaves one side empty), leaves of at most leaf_size boxes (more
// only below max_depth), each node stored before its subtrees (the left child next to it).
// Node bounds are the exact min / max of their boxes' bounds, so a box that overlaps a query box
// (the comparisons of aabb_overlap) lies in nodes that overlap it too: a query yields every such
// box. A box with a NaN bound overlaps nothing (every comparison with NaN is false) and is left
// out. Queries do not allocate; the tree is immutable once built (copies can share it).
class static_aabb_tree {
public:
    static constexpr std::size_t leaf_size = 4;
    static constexpr std::size_t scan_below = 16; // queries scan this many boxes or fewer
    static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

    static_aabb_tree() = default;

    // Box k is [lo(k), hi(k)] of boxes[k] (any type with .lo and .hi Eigen::Vector3d).
    template <class Boxes>
    explicit static_aabb_tree(const Boxes& boxes) {
        if (boxes.size() >= none)
            throw error(errc::invalid_parameter, "more than 2^32 - 2 obstacles");
        std::vector<entry> es;
        es.reserve(boxes.size());
        for (std::size_t k = 0; k < boxes.size(); ++k) {
            const auto& b = boxes[k];
            if (b.lo.array().isNaN().any() || b.hi.array().isNaN().any()) continue;
            es.push_back({b.lo, b.hi, 0.5 * (b.lo + b.hi), static_cast<std::uint32_t>(k)});
        }
        if (es.empty()) return;
        nodes_.reserve(2 * (es.size() / leaf_size + 1));
        build(es, 0, es.size(), 0);
        items_.reserve(es.size());
        for (const auto& e : es)
            items_.push_back(
                {{e.lo.x(), e.lo.y(), e.lo.z()}, {e.hi.x(), e.hi.y(), e.hi.z()}, e.index});
    }

    [[nodiscard]] bool empty() const noexcept { return nodes_.empty(); }
    [[nodiscard]] std::size_t node_count() const noexcept { return nodes_.size(); }
    [[nodiscard]] std::size_t size() const noexcept { return items_.size(); }

    // Calls f(k) for the boxes k that overlap [lo, hi] (aabb_overlap's comparisons), in tree
    // order, until f returns true; returns that k, or `none`.
    template <class F>
    [[nodiscard]] std::uint32_t find(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                     F&& f) const {
        if (nodes_.empty()) return none;
        // A few boxes: one scan of them beats the descent (the same boxes, in leaf order).
        if (items_.size() <= scan_below) {
            for (const item& it : items_)
                if (overlaps(it, lo, hi) && f(it.index)) return it.index;
            return none;
        }
        std::array<std::uint32_t, max_depth>
            stack; // not zeroed: written before read (a memset per query cost 8 % of a check)
        std::size_t top = 0;
        std::uint32_t n = 0;
        for (;;) {
            const node& nd = nodes_[n];
            if (overlaps(nd, lo, hi)) {
                if (nd.count > 0) {
                    for (std::uint32_t k = nd.start; k < nd.start + nd.count; ++k)
                        if (overlaps(items_[k], lo, hi) && f(items_[k].index))
                            return items_[k].index;
                } else {
                    stack[top++] = nd.start; // right child; the left one is next in the array
                    n = n + 1;
                    continue;
                }
            }
            if (top == 0) return none;
            n = stack[--top];
        }
    }

private:
    // Deeper nodes are leaves, whatever their size (centres spaced 2^-k apart would otherwise
    // peel off one box per level); one stack slot per level.
    static constexpr std::size_t max_depth = 64;

    struct node {
        double lo[3], hi[3];
        std::uint32_t start; // leaf: first item; inner node: the right child
        std::uint32_t count; // leaf: number of items (> 0); inner node: 0
    };
    struct item { // a box, in leaf order
        double lo[3], hi[3];
        std::uint32_t index;
    };
    struct entry {
        Eigen::Vector3d lo, hi, centre;
        std::uint32_t index;
    };

    template <class Box>
    [[nodiscard]] static bool overlaps(const Box& nd, const Eigen::Vector3d& lo,
                                       const Eigen::Vector3d& hi) noexcept {
        return lo.x() <= nd.hi[0] && lo.y() <= nd.hi[1] && lo.z() <= nd.hi[2] &&
               nd.lo[0] <= hi.x() && nd.lo[1] <= hi.y() && nd.lo[2] <= hi.z();
    }

    void build(std::vector<entry>& es, std::size_t begin, std::size_t end, std::size_t depth) {
        const std::size_t me = nodes_.size();
        nodes_.push_back({});
        Eigen::Vector3d lo = es[begin].lo, hi = es[begin].hi;
        Eigen::Vector3d clo = es[begin].centre, chi = es[begin].centre;
        for (std::size_t k = begin + 1; k < end; ++k) {
            lo = lo.cwiseMin(es[k].lo);
            hi = hi.cwiseMax(es[k].hi);
            clo = clo.cwiseMin(es[k].centre);
            chi = chi.cwiseMax(es[k].centre);
        }
        for (int a = 0; a < 3; ++a) {
            nodes_[me].lo[a] = lo(a);
            nodes_[me].hi[a] = hi(a);
        }
        if (end - begin <= leaf_size || depth + 1 >= max_depth) {
            nodes_[me].start = static_cast<std::uint32_t>(begin);
            nodes_[me].count = static_cast<std::uint32_t>(end - begin);
            return;
        }
        // Split at the middle of the centres' extent along its longest axis: a cluster far from
        // the others (obstacles 50 m away) gets its own subtree at once. If all centres fall on
        // one side, split at the median instead.
        Eigen::Index axis = 0;
        (chi - clo).maxCoeff(&axis);
        const double cut = 0.5 * (clo(axis) + chi(axis));
        const auto first = es.begin() + static_cast<std::ptrdiff_t>(begin);
        const auto last = es.begin() + static_cast<std::ptrdiff_t>(end);
        std::size_t mid = static_cast<std::size_t>(
            std::partition(first, last, [&](const entry& e) { return e.centre(axis) < cut; }) -
            es.begin());
        if (mid == begin || mid == end) {
            mid = begin + (end - begin) / 2;
            std::nth_element(first, es.begin() + static_cast<std::ptrdiff_t>(mid), last,
                             [axis](const entry& x, const entry& y) {
                                 return x.centre(axis) < y.centre(axis) ||
                                        (x.centre(axis) == y.centre(axis) && x.index < y.index);
                             });
        }
        build(es, begin, mid, depth + 1);
        nodes_[me].start = static_cast<std::uint32_t>(nodes_.size());
        nodes_[me].count = 0;
        build(es, mid, end, depth + 1);
    }

    std::vector<node> nodes_;
    std::vector<item> items_;
};

} // namespace fcl_detail

// ---------------------------------------------------------------------------------------------
// The checker

// The pair test behind the filters (narrow_phase, setting narrow_phase): collision/settings.hpp.

template <link_model Model>
class motion_certifier;
struct motion_certificate;

namespace fcl_detail {
// A pointer that a copy does not share: the copy starts empty (a checker's certifier holds a
// checker of its own, so each copy makes its own on first use).
template <class T>
struct fresh_on_copy {
    std::unique_ptr<T> p;
    fresh_on_copy() = default;
    fresh_on_copy(const fresh_on_copy&) noexcept {}
    fresh_on_copy& operator=(const fresh_on_copy&) noexcept {
        p.reset();
        return *this;
    }
    fresh_on_copy(fresh_on_copy&&) noexcept = default;
    fresh_on_copy& operator=(fresh_on_copy&&) noexcept = default;
    ~fresh_on_copy() = default;
};
} // namespace fcl_detail

template <link_model Model>
class fcl_checker {
    friend class motion_certifier<Model>;

public:
    using model_type = Model;
    using configuration = typename Model::configuration;
    using frames_type = typename Model::frames_type;

    // Throws std::invalid_argument on a link or obstacle index out of range, a self pair of a link
    // with itself or a bad shape size.
    fcl_checker(Model model, const std::vector<geometry::link_shape>& robot,
                const std::vector<geometry::primitive>& scene,
                const std::vector<geometry::link_pair>& self_pairs,
                const std::vector<geometry::obstacle_exclusion>& exclusions = {})
        : model_(std::move(model)), link_count_(link_count_of(model_)) {
        if constexpr (requires { frames_.resize(link_count_); }) {
            frames_.resize(link_count_);
            for (auto& f : lane_scalar_)
                f.resize(link_count_);
        }
        // Robot shapes, most distal link first: the order of the obstacle tests.
        std::vector<geometry::link_shape> sorted = robot;
        std::stable_sort(sorted.begin(), sorted.end(),
                         [](const geometry::link_shape& x, const geometry::link_shape& y) {
                             return x.link > y.link;
                         });
        for (const auto& ls : sorted) {
            if (ls.link >= link_count_)
                throw error(errc::invalid_parameter, "collision shape '" +
                                                         std::string(ls.shape.name) +
                                                         "' on a link out of range");
            robot_.push_back(make_placed(ls.shape));
            robot_shapes_.push_back(ls);
            robot_link_.push_back(ls.link);
            robot_offset_.push_back(ls.shape.pose);
            robot_name_.push_back(ls.shape.name);
        }
        for (const auto& p : scene) {
            scene_.push_back(make_placed(p));
            scene_.back().tf = p.pose;
            scene_.back().update_bounds();
            scene_name_.emplace_back(p.name);
        }
        // Robot x scene: every pair but the excluded ones, robot shape by robot shape (hand
        // first), the obstacles through the broad phase; then the self pairs in the given order.
        for (const auto& ex : exclusions)
            if (ex.link >= link_count_ || ex.obstacle >= scene_.size())
                throw error(errc::invalid_parameter, "obstacle exclusion out of range");
        excluded_begin_.assign(robot_.size() + 1, 0);
        for (std::size_t i = 0; i < robot_.size(); ++i) {
            const std::size_t first = excluded_.size();
            for (const auto& ex : exclusions)
                if (ex.link == robot_link_[i])
                    excluded_.push_back(static_cast<std::uint32_t>(ex.obstacle));
            std::sort(excluded_.begin() + static_cast<std::ptrdiff_t>(first), excluded_.end());
            excluded_.erase(std::unique(excluded_.begin() + static_cast<std::ptrdiff_t>(first),
                                        excluded_.end()),
                            excluded_.end());
            excluded_begin_[i + 1] = static_cast<std::uint32_t>(excluded_.size());
        }
        scene_pair_count_ = robot_.size() * scene_.size() - excluded_.size();
        tree_ = std::make_shared<const fcl_detail::static_aabb_tree>(scene_);
        for (const auto& lp : self_pairs) {
            if (lp.a >= link_count_ || lp.b >= link_count_ || lp.a == lp.b)
                throw error(errc::invalid_parameter, "bad self-collision link pair (" +
                                                         std::to_string(lp.a) + ", " +
                                                         std::to_string(lp.b) + ")");
            for (std::size_t i = 0; i < robot_.size(); ++i)
                for (std::size_t j = 0; j < robot_.size(); ++j)
                    if (robot_link_[i] == lp.a && robot_link_[j] == lp.b)
                        self_.push_back(
                            {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
        }
        request_.num_max_contacts = 1;
        request_.enable_contact = false;
        // The lanes tier's view of the same pairs (sphere_batch.hpp).
        std::vector<sphere_batch_model::body> bodies;
        for (std::uint32_t i = 0; i < robot_.size(); ++i) {
            sphere_batch_model::body b;
            b.link = robot_link_[i];
            b.offset = robot_offset_[i];
            b.cover = robot_[i].spheres.shared();
            b.mesh = robot_[i].kind == geometry::shape_kind::mesh;
            lanes_on_ = lanes_on_ || b.mesh;
            for (std::uint32_t k = 0; k < scene_.size(); ++k)
                if (!excluded(i, k)) b.obstacles.push_back(k);
            bodies.push_back(std::move(b));
        }
        std::vector<sphere_batch_model::obstacle> obstacles;
        for (const auto& o : scene_)
            obstacles.push_back({o.kind, o.size, o.tf, o.spheres.shared()});
        std::vector<std::pair<std::uint32_t, std::uint32_t>> self;
        for (const auto& pr : self_)
            self.emplace_back(pr.i, pr.j);
        batch_ = sphere_batch<batch_lanes>(
            std::make_shared<const sphere_batch_model>(bodies, obstacles, self));
    }

    // Configurations per batch of valid_lanes (the SIMD width of the lanes tier).
    static constexpr std::size_t batch_lanes = collision::batch_lanes;

    // The verdicts of is_valid for n <= batch_lanes configurations *qs[0 .. n-1] at once: bit l
    // set when *qs[l] is collision-free. Counts n checks. With the lanes tier on (the default):
    // batched FK, every pair's covering spheres in SIMD over the lanes (sphere_batch.hpp), and
    // only the pairs they leave open go, lane by lane, through is_valid's tests (the analytic
    // narrow phase, the sphere tree, FCL). A lane with a NaN or Inf coordinate is not free.
    // Throws invalid_parameter for n == 0 or n > batch_lanes.
    [[nodiscard]] unsigned valid_lanes(const configuration* const* qs, std::size_t n) {
        return lanes(qs, n, false);
    }
    // Whether all n configurations are collision-free: valid_lanes, stopping at the first
    // collision found (a motion check needs no more). Counts n checks.
    [[nodiscard]] bool all_valid(const configuration* const* qs, std::size_t n) {
        const unsigned got = lanes(qs, n, true); // throws for a bad n
        return got == (1u << n) - 1u;
    }
    // The batch's FCL-free half (sphere_batch.hpp): pairs left open to the exact tests so far.
    [[nodiscard]] std::size_t lanes_opened() const noexcept { return batch_.opened(); }

private:
    [[nodiscard]] unsigned lanes(const configuration* const* qs, std::size_t n, bool stop) {
        if (n == 0 || n > batch_lanes)
            throw error(errc::invalid_parameter, "valid_lanes: a batch of " + std::to_string(n) +
                                                     " configurations (1 .. " +
                                                     std::to_string(batch_lanes) + ")");
        unsigned active = 0;
        std::size_t first = n;
        for (std::size_t l = 0; l < n; ++l)
            if (finite(*qs[l])) {
                active |= 1u << l;
                if (first == n) first = l;
            }
        if (!lanes_on_) {
            unsigned free = 0;
            for (std::size_t l = 0; l < n; ++l) {
                if (is_valid(*qs[l]))
                    free |= 1u << l;
                else if (stop)
                    return 0;
            }
            return free;
        }
        if (stop && active != (1u << n) - 1u) {
            checks_ += n;
            return 0;
        }
        checks_ += n;
        if (active == 0) return 0;
        std::array<const configuration*, batch_lanes> q{};
        for (std::size_t l = 0; l < batch_lanes; ++l)
            q[l] = (active >> l & 1u) ? qs[l] : qs[first];
        robots::link_frames_lanes<batch_lanes>(model_, q.data(), lane_frames_, frames_);
        // An open pair of lane l: the lane's frames (scalar FK, once per lane), the pair's shapes
        // placed, then is_valid's test of that pair.
        unsigned framed = 0, exact_lanes = 0; // lanes with an open pair; of them, with FCL
        const auto exact = [&](std::size_t l, const open_pair& p) {
            if (!(framed >> l & 1u)) {
                model_.link_frames(*q[l], lane_scalar_[l]);
                framed |= 1u << l;
            }
            const auto& fr = lane_scalar_[l];
            const std::size_t before = fcl_calls_;
            bool hit = false;
            if (p.self) {
                const auto& pr = self_[p.b];
                place_shape(pr.i, fr);
                place_shape(pr.j, fr);
                hit = collides(robot_[pr.i], robot_[pr.j], false);
            } else {
                place_shape(p.a, fr);
                hit = collides(robot_[p.a], scene_[p.b], false);
            }
            if (fcl_calls_ != before) exact_lanes |= 1u << l;
            return hit;
        };
        const unsigned free = batch_.run(lane_frames_, active, exact, stop);
        exact_checks_ += static_cast<std::size_t>(std::popcount(exact_lanes));
        lanes_free_ += static_cast<std::size_t>(std::popcount(free & ~framed));
        return free;
    }

public:
    // The lanes tier of valid_lanes and all_valid: on by default when some robot body is a mesh
    // (a robot of primitives only, the TX90 + SAH, is checked faster by is_valid's analytic
    // narrow phase: docs/benchmarks.md); off, they are is_valid lane by lane.
    void set_lanes_tier(bool on) noexcept { lanes_on_ = on; }
    [[nodiscard]] bool lanes_tier() const noexcept { return lanes_on_; }
    // Configurations the lanes tier proved free with no further test.
    [[nodiscard]] std::size_t lanes_free() const noexcept { return lanes_free_; }

    // true = collision-free. Counts one check. A configuration with a NaN or Inf coordinate is
    // not collision-free: its frames are not finite, every bound would be NaN and no pair tested.
    [[nodiscard]] bool is_valid(const configuration& c) {
        const std::size_t before = fcl_calls_;
        const bool free = is_valid_impl(c);
        if (fcl_calls_ != before) ++exact_checks_;
        return free;
    }

    // The same verdict as is_valid, every robot-obstacle pair tested without the broad phase (as
    // before it existed): the reference of the tests and the "before" of bench_micro. Counts one
    // check and shares the last-hit memo with is_valid.
    [[nodiscard]] bool is_valid_brute_force(const configuration& c) {
        ++checks_;
        if (!finite(c)) return false;
        model_.link_frames(c, frames_);
        if (memo_hit_placing()) return false;
        place_shapes();
        for (std::uint32_t i = 0; i < robot_.size(); ++i)
            for (std::uint32_t k = 0; k < scene_.size(); ++k)
                if (!(last_.scene && last_.i == i && last_.j == k) && !excluded(i, k) &&
                    collides_scene(i, k)) {
                    last_ = {i, k, true, true};
                    return false;
                }
        return self_free();
    }

    // The sphere tier (default on): pairs with a mesh are first tested by covering spheres.
    void set_sphere_tier(bool on) noexcept { spheres_ = on; }
    [[nodiscard]] bool sphere_tier() const noexcept { return spheres_; }
    // Pair tests that reached the sphere tier, and those it proved apart; is_valid calls in which
    // some pair went on to FCL (tier 2: the pairs no cheaper test decides; fcl_calls counts them).
    [[nodiscard]] std::size_t sphere_tests() const noexcept { return sphere_tests_; }
    [[nodiscard]] std::size_t sphere_apart() const noexcept { return sphere_apart_; }
    [[nodiscard]] std::size_t exact_checks() const noexcept { return exact_checks_; }

private:
    [[nodiscard]] bool is_valid_impl(const configuration& c) {
        ++checks_;
        if (!finite(c)) return false;
        // The pair that collided last time first, with only its shapes placed: most checks of a
        // planner collide, and mostly with that pair again.
        model_.link_frames(c, frames_);
        if (memo_hit_placing()) return false;
        place_shapes();
        const fcl_detail::static_aabb_tree& tree = *tree_;
        for (std::uint32_t i = 0; i < robot_.size(); ++i) {
            const auto& a = robot_[i];
            const std::uint32_t j = tree.find(a.lo, a.hi, [&](std::uint32_t k) {
                return !(last_.scene && last_.i == i && last_.j == k) && !excluded(i, k) &&
                       collides_scene(i, k);
            });
            if (j != fcl_detail::static_aabb_tree::none) {
                last_ = {i, j, true, true};
                return false;
            }
        }
        return self_free();
    }

public:
    // The pair test behind the filters (default: FCL's).
    void set_narrow_phase(narrow_phase n) noexcept { narrow_ = n; }
    [[nodiscard]] narrow_phase narrow_phase_used() const noexcept { return narrow_; }
    // Pair tests that reached fcl::collide so far (is_valid and is_valid_brute_force).
    [[nodiscard]] std::size_t fcl_calls() const noexcept { return fcl_calls_; }

    // Certified motions (collision/certified_motion.hpp): the straight motion a -> b proved free
    // as a whole, by a motion_certifier made from a copy of this checker at the first call (FCL's
    // exact tests, whatever the narrow phase; a copy of the checker starts without one).
    [[nodiscard]] bool
    motion_certified(const configuration& a,
                     const configuration& b) requires robots::has_kinematic_tree<Model>;
    [[nodiscard]] motion_certificate
    certify_motion(const configuration& a,
                   const configuration& b) requires robots::has_kinematic_tree<Model>;
    // Clearance bounds and configurations the certified motions took so far.
    [[nodiscard]] std::pair<std::size_t, std::size_t> certification_counts() const noexcept;

    // Number of is_valid calls so far (clearance does not count).
    [[nodiscard]] std::size_t checks() const noexcept { return checks_; }
    void reset_checks() noexcept { checks_ = 0; }

    // Minimum distance over robot-scene and self pairs (metres); <= 0 when some pair collides
    // (minus the deepest penetration FCL reports, or 0). Diagnostics: not tuned for speed.
    [[nodiscard]] double clearance(const configuration& c) { return closest(c).distance; }

    struct closest_pair {
        double distance = std::numeric_limits<double>::infinity();
        std::string_view robot_shape; // shape names (may be empty)
        std::string_view other_shape; // obstacle or robot shape
        bool self = false;
    };

    // clearance() with the names of the closest pair.
    [[nodiscard]] closest_pair closest(const configuration& c) {
        place(c);
        closest_pair best;
        fcl::DistanceRequestd dreq;
        fcl::CollisionRequestd creq(1, true);
        // Every pair in the order of the pair list (robot shape by robot shape, obstacles in
        // scene order, then the self pairs): ties go to the first, as they always did.
        const auto visit = [&](std::size_t i, const fcl_detail::placed& b, bool self,
                               std::string_view other) {
            const auto& a = robot_[i];
            if (fcl_detail::aabb_gap(a, b) >= best.distance) return;
            double d = 0.0;
            fcl::CollisionResultd cres;
            if (fcl::collide(a.geometry.get(), a.tf, b.geometry.get(), b.tf, creq, cres) > 0) {
                double depth = 0.0;
                for (std::size_t k = 0; k < cres.numContacts(); ++k)
                    depth = std::max(depth, cres.getContact(k).penetration_depth);
                d = -depth;
            } else {
                fcl::DistanceResultd dres;
                d = fcl::distance(a.geometry.get(), a.tf, b.geometry.get(), b.tf, dreq, dres);
                if (d < 0.0) d = 0.0; // FCL reports -1 for touching shapes it missed above
            }
            if (d < best.distance) {
                best.distance = d;
                best.robot_shape = robot_name_[i];
                best.other_shape = other;
                best.self = self;
            }
        };
        for (std::uint32_t i = 0; i < robot_.size(); ++i)
            for (std::uint32_t k = 0; k < scene_.size(); ++k)
                if (!excluded(i, k)) visit(i, scene_[k], false, scene_name_[k]);
        for (const auto& pr : self_)
            visit(pr.i, robot_[pr.j], true, robot_name_[pr.j]);
        return best;
    }

    [[nodiscard]] const Model& model() const noexcept { return model_; }
    [[nodiscard]] std::size_t link_count() const noexcept { return link_count_; }
    [[nodiscard]] std::size_t robot_shape_count() const noexcept { return robot_.size(); }
    [[nodiscard]] std::size_t obstacle_count() const noexcept { return scene_.size(); }
    // Robot-obstacle pairs (all but the excluded ones) and self pairs, at shape level.
    [[nodiscard]] std::size_t pair_count() const noexcept {
        return scene_pair_count_ + self_.size();
    }

private:
    struct self_pair {
        std::uint32_t i, j; // robot shapes
    };
    struct hit {
        std::uint32_t i = 0, j = 0; // robot shape, and obstacle (scene) or self pair index
        bool scene = false;
        bool any = false;
    };

    [[nodiscard]] static fcl_detail::placed make_placed(const geometry::primitive& p) {
        fcl_detail::placed s;
        s.geometry = fcl_detail::make_geometry(p);
        s.kind = p.kind;
        s.size = p.size;
        s.offset = p.offset;
        s.init_bounds();
        if (p.kind == geometry::shape_kind::mesh && p.mesh) {
            s.fit_mesh_capsule(p.mesh->vertices);
            auto pts = p.mesh->vertices;
            std::sort(pts.begin(), pts.end(),
                      [](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
                          return std::lexicographical_compare(x.data(), x.data() + 3, y.data(),
                                                              y.data() + 3);
                      });
            pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
            s.points = std::make_shared<const std::vector<Eigen::Vector3d>>(std::move(pts));
        }
        s.spheres = geometry::placed_cover(geometry::shared_cover(p));
        return s;
    }

    [[nodiscard]] static bool finite(const configuration& c) noexcept {
        if constexpr (requires { c.allFinite(); })
            return c.allFinite();
        else
            return true;
    }

    void place(const configuration& c) {
        model_.link_frames(c, frames_);
        place_shapes();
    }
    // Robot shape i in the world, from the frames of the last link_frames call.
    void place_shape(std::size_t i) { place_shape(i, frames_); }
    void place_shape(std::size_t i, const frames_type& frames) {
        robot_[i].tf = frames[robot_link_[i]] * robot_offset_[i];
        robot_[i].update_bounds();
        robot_[i].spheres.moved();
    }
    void place_shapes() {
        for (std::size_t i = 0; i < robot_.size(); ++i)
            place_shape(i);
    }

    [[nodiscard]] bool excluded(std::uint32_t i, std::uint32_t k) const noexcept {
        const auto b = excluded_.begin() + excluded_begin_[i];
        const auto e = excluded_.begin() + excluded_begin_[i + 1];
        return b != e && std::binary_search(b, e, k);
    }

    // spheres: whether the sphere tier may decide (the lanes tier has descended the same trees).
    [[nodiscard]] bool collides(fcl_detail::placed& a, fcl_detail::placed& b, bool spheres = true) {
        if (!fcl_detail::may_touch(a, b)) return false;
        const bool ma = a.kind == geometry::shape_kind::mesh,
                   mb = b.kind == geometry::shape_kind::mesh;
        if (narrow_ == narrow_phase::analytic) {
            // A mesh is tested as its bounding box first: apart means apart; else the spheres,
            // then FCL decide.
            const auto v = geometry::narrow::intersect(
                {ma ? geometry::shape_kind::box : a.kind, a.size, ma ? a.box_tf : a.tf},
                {mb ? geometry::shape_kind::box : b.kind, b.size, mb ? b.box_tf : b.tf});
            if (v == geometry::narrow::verdict::apart) return false;
            if (v == geometry::narrow::verdict::touching && !ma && !mb) return true;
        }
        // A mesh: its covering spheres (covering_spheres.hpp: they contain its triangles; none
        // touching the other shape, or the other's spheres, proves the pair apart).
        if (spheres && spheres_ && (ma || mb)) {
            ++sphere_tests_;
            if (fcl_detail::spheres_apart(a, b)) {
                ++sphere_apart_;
                return false;
            }
        }
        ++fcl_calls_;
        result_.clear();
        return fcl::collide(a.geometry.get(), a.tf, b.geometry.get(), b.tf, request_, result_) > 0;
    }
    [[nodiscard]] bool collides_scene(std::uint32_t i, std::uint32_t k) {
        return collides(robot_[i], scene_[k]);
    }

    // The pair that collided last time, its robot shapes placed first (the frames are).
    [[nodiscard]] bool memo_hit_placing() {
        if (!last_.any) return false;
        if (last_.scene) {
            place_shape(last_.i);
            return collides_scene(last_.i, last_.j);
        }
        const auto& pr = self_[last_.j];
        place_shape(pr.i);
        place_shape(pr.j);
        return collides(robot_[pr.i], robot_[pr.j]);
    }

    // The self pairs, after the scene: true if none collides.
    [[nodiscard]] bool self_free() {
        for (std::uint32_t k = 0; k < self_.size(); ++k) {
            if (last_.any && !last_.scene && last_.j == k) continue;
            const auto& pr = self_[k];
            if (collides(robot_[pr.i], robot_[pr.j])) {
                last_ = {0, k, false, true};
                return false;
            }
        }
        return true;
    }

    Model model_;
    std::size_t link_count_ = 0;
    frames_type frames_{};
    std::vector<fcl_detail::placed> robot_;
    std::vector<geometry::link_shape>
        robot_shapes_; // as given, in robot_'s order (displacement bounds)
    std::vector<std::size_t> robot_link_;
    std::vector<Eigen::Isometry3d> robot_offset_;
    std::vector<std::string> robot_name_;
    std::vector<fcl_detail::placed> scene_;
    std::vector<std::string> scene_name_; // owned: scene names may come from a file
    // Obstacles not tested against robot shape i: excluded_[excluded_begin_[i] ..
    // excluded_begin_[i + 1]), sorted.
    std::vector<std::uint32_t> excluded_;
    std::vector<std::uint32_t> excluded_begin_;
    std::size_t scene_pair_count_ = 0;
    // The broad phase over scene_'s world AABBs: immutable, shared by copies.
    std::shared_ptr<const fcl_detail::static_aabb_tree> tree_;
    std::vector<self_pair> self_;
    fcl::CollisionRequestd request_;
    fcl::CollisionResultd result_;
    std::size_t checks_ = 0;
    std::size_t fcl_calls_ = 0;
    std::size_t sphere_tests_ = 0, sphere_apart_ = 0, exact_checks_ = 0;
    bool spheres_ = true;
    narrow_phase narrow_ = narrow_phase::fcl;
    hit last_; // the pair that collided last time
    sphere_batch<batch_lanes> batch_;
    std::vector<robots::frame_lanes<batch_lanes>> lane_frames_;
    std::array<frames_type, batch_lanes> lane_scalar_{}; // link_frames of the lanes with open pairs
    bool lanes_on_ = false; // on when some robot body is a mesh (set_lanes_tier)
    std::size_t lanes_free_ = 0;
    fcl_detail::fresh_on_copy<motion_certifier<Model>> certifier_;
};

} // namespace pcaprm::collision

// The certified motion check and fcl_checker's members that use it.
#include "certified_motion.hpp"
