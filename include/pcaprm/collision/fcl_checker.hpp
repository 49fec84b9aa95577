#pragma once
// A state validity checker on FCL 0.7 for any kinematic model that yields one rigid transform per
// link. The robot is a list of primitive shapes attached to links, the world a static list of
// primitive obstacles, and self-collision a list of link pairs. is_valid(c) is the hot path:
//
//   1. model.link_frames(c, frames); world pose and world AABB of every robot shape;
//   2. robot shapes vs obstacles, most distal link first (hands and tools hit things first), then
//      the self pairs; the pair that collided last time is tried before everything else;
//   3. a pair reaches fcl::collide only if its AABBs overlap and its bounding capsules (exact for
//      capsules, containing for boxes and cylinders) intersect; first collision returns false.
//
// Geometry (std::shared_ptr<fcl::CollisionGeometryd>) is built once and shared by copies, so a
// copy per thread is cheap; a copy owns its frames, counters and last-hit memo. The check itself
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

#include "../robots/robot.hpp"
#include "geometry_bounds.hpp"
#include "shapes.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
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

[[nodiscard]] inline std::shared_ptr<fcl::CollisionGeometryd> make_geometry(const primitive& p) {
    const auto& s = p.size;
    if (!s.allFinite())
        throw error(errc::not_finite,
                    "collision shape '" + std::string(p.name) + "' has a NaN or Inf size");
    if (s.minCoeff() < 0.0)
        throw error(errc::non_positive_radius,
                    "collision shape '" + std::string(p.name) + "' has a negative size");
    // The readers' bound (geometry_bounds.hpp): beyond it the filters' squares lose meaning. A
    // mesh: its vertices, as the mesh readers check them.
    const bool sized = p.kind == shape_kind::mesh
                           ? !p.mesh || (within_geometry_bounds(p.mesh->lower()) &&
                                         within_geometry_bounds(p.mesh->upper()))
                           : within_geometry_bounds(s);
    if (!sized || !within_geometry_bounds(p.pose.translation()))
        throw error(errc::out_of_bounds, "collision shape '" + std::string(p.name) +
                                             "' has a size or position above 1e6 m");
    switch (p.kind) {
    case shape_kind::box:
        return std::make_shared<fcl::Boxd>(s.x(), s.y(), s.z());
    case shape_kind::capsule:
        return std::make_shared<fcl::Capsuled>(s.x(), s.y());
    case shape_kind::cylinder:
        return std::make_shared<fcl::Cylinderd>(s.x(), s.y());
    case shape_kind::sphere:
        return std::make_shared<fcl::Sphered>(s.x());
    case shape_kind::mesh: {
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
    shape_kind kind = shape_kind::sphere;
    Eigen::Vector3d size = Eigen::Vector3d::Zero();
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
    Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p1 = Eigen::Vector3d::Zero();
    double r = 0.0;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero(); // a mesh's bounds centre (local)
    // Local bounding capsule: half-segment along local axis `axis`, radius r (set once).
    int axis = 2;
    double half = 0.0;

    void init_bounds() noexcept {
        const auto& s = size;
        switch (kind) {
        case shape_kind::box:
        case shape_kind::mesh: { // a mesh: its local bounding box
            const Eigen::Vector3d h = 0.5 * s;
            Eigen::Index i = 0;
            h.maxCoeff(&i);
            axis = static_cast<int>(i);
            half = h(i);
            const double a = h((i + 1) % 3), b = h((i + 2) % 3);
            r = std::sqrt(a * a + b * b);
            break;
        }
        case shape_kind::capsule:
        case shape_kind::cylinder:
            axis = 2;
            half = 0.5 * s.y();
            r = s.x();
            break;
        case shape_kind::sphere:
            axis = 2;
            half = 0.0;
            r = s.x();
            break;
        }
    }

    void update_bounds() noexcept {
        const Eigen::Matrix3d& R = tf.linear();
        const Eigen::Vector3d c = kind == shape_kind::mesh ? tf * offset : tf.translation();
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        switch (kind) {
        case shape_kind::box:
        case shape_kind::mesh:
            e = R.cwiseAbs() * (0.5 * size);
            break;
        case shape_kind::capsule:
            e = R.col(2).cwiseAbs() * (0.5 * size.y()) + Eigen::Vector3d::Constant(size.x());
            break;
        case shape_kind::cylinder: {
            const Eigen::Vector3d a = R.col(2);
            for (int k = 0; k < 3; ++k)
                e(k) = std::abs(a(k)) * 0.5 * size.y() +
                       size.x() * std::sqrt(std::max(0.0, 1.0 - a(k) * a(k)));
            break;
        }
        case shape_kind::sphere:
            e = Eigen::Vector3d::Constant(size.x());
            break;
        }
        lo = c - e;
        hi = c + e;
        const Eigen::Vector3d d = R.col(axis) * half;
        p0 = c - d;
        p1 = c + d;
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

// Squared distance between segments p1-q1 and p2-q2 (Ericson, Real-Time Collision Detection 5.1.9).
[[nodiscard]] inline double segment_distance2(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                                              const Eigen::Vector3d& p2,
                                              const Eigen::Vector3d& q2) noexcept {
    constexpr double eps = 1e-18;
    const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    double s = 0.0, t = 0.0;
    if (a <= eps && e <= eps) return r.squaredNorm();
    if (a <= eps) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (e <= eps) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2), denom = a * e - b * b;
            s = denom > eps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0.0) {
                t = 0.0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1.0) {
                t = 1.0;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    return (p1 + d1 * s - (p2 + d2 * t)).squaredNorm();
}

// The cheap, conservative part of a pair test: false means "certainly apart".
[[nodiscard]] inline bool may_touch(const placed& a, const placed& b) noexcept {
    if (!aabb_overlap(a, b)) return false;
    const double rr = a.r + b.r;
    return segment_distance2(a.p0, a.p1, b.p0, b.p1) <= rr * rr;
}

} // namespace fcl_detail

// ---------------------------------------------------------------------------------------------
// The checker

template <link_model Model>
class fcl_checker {
public:
    using model_type = Model;
    using configuration = typename Model::configuration;
    using frames_type = typename Model::frames_type;

    // Throws std::invalid_argument on a link or obstacle index out of range, a self pair of a link
    // with itself or a bad shape size.
    fcl_checker(Model model, const std::vector<link_shape>& robot,
                const std::vector<primitive>& scene, const std::vector<link_pair>& self_pairs,
                const std::vector<obstacle_exclusion>& exclusions = {})
        : model_(std::move(model)), link_count_(link_count_of(model_)) {
        if constexpr (requires { frames_.resize(link_count_); }) frames_.resize(link_count_);
        // Robot shapes, most distal link first: the order of the obstacle tests.
        std::vector<link_shape> sorted = robot;
        std::stable_sort(sorted.begin(), sorted.end(),
                         [](const link_shape& x, const link_shape& y) { return x.link > y.link; });
        for (const auto& ls : sorted) {
            if (ls.link >= link_count_)
                throw error(errc::invalid_parameter, "collision shape '" +
                                                         std::string(ls.shape.name) +
                                                         "' on a link out of range");
            robot_.push_back(make_placed(ls.shape));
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
        // Shape-level pairs: robot x scene first (hand first), then self pairs in the given order.
        for (const auto& ex : exclusions)
            if (ex.link >= link_count_ || ex.obstacle >= scene_.size())
                throw error(errc::invalid_parameter, "obstacle exclusion out of range");
        const auto excluded = [&](std::size_t link, std::size_t obstacle) {
            return std::any_of(exclusions.begin(), exclusions.end(), [&](const auto& ex) {
                return ex.link == link && ex.obstacle == obstacle;
            });
        };
        for (std::size_t i = 0; i < robot_.size(); ++i)
            for (std::size_t j = 0; j < scene_.size(); ++j)
                if (!excluded(robot_link_[i], j))
                    pairs_.push_back(
                        {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), true});
        for (const auto& lp : self_pairs) {
            if (lp.a >= link_count_ || lp.b >= link_count_ || lp.a == lp.b)
                throw error(errc::invalid_parameter, "bad self-collision link pair (" +
                                                         std::to_string(lp.a) + ", " +
                                                         std::to_string(lp.b) + ")");
            for (std::size_t i = 0; i < robot_.size(); ++i)
                for (std::size_t j = 0; j < robot_.size(); ++j)
                    if (robot_link_[i] == lp.a && robot_link_[j] == lp.b)
                        pairs_.push_back(
                            {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), false});
        }
        request_.num_max_contacts = 1;
        request_.enable_contact = false;
    }

    // true = collision-free. Counts one check.
    [[nodiscard]] bool is_valid(const configuration& c) {
        ++checks_;
        place(c);
        if (last_hit_ < pairs_.size() && collides(pairs_[last_hit_])) return false;
        for (std::size_t k = 0; k < pairs_.size(); ++k) {
            if (k == last_hit_) continue;
            if (collides(pairs_[k])) {
                last_hit_ = k;
                return false;
            }
        }
        return true;
    }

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
        for (const auto& pr : pairs_) {
            const auto& a = robot_[pr.i];
            const auto& b = pr.scene ? scene_[pr.j] : robot_[pr.j];
            if (fcl_detail::aabb_gap(a, b) >= best.distance) continue;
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
                best.robot_shape = robot_name_[pr.i];
                best.other_shape = pr.scene ? scene_name_[pr.j] : robot_name_[pr.j];
                best.self = !pr.scene;
            }
        }
        return best;
    }

    [[nodiscard]] const Model& model() const noexcept { return model_; }
    [[nodiscard]] std::size_t link_count() const noexcept { return link_count_; }
    [[nodiscard]] std::size_t robot_shape_count() const noexcept { return robot_.size(); }
    [[nodiscard]] std::size_t obstacle_count() const noexcept { return scene_.size(); }
    [[nodiscard]] std::size_t pair_count() const noexcept { return pairs_.size(); }

private:
    struct shape_pair {
        std::uint32_t i, j; // robot shape, and obstacle (scene) or robot shape (self)
        bool scene;
    };

    [[nodiscard]] static fcl_detail::placed make_placed(const primitive& p) {
        fcl_detail::placed s;
        s.geometry = fcl_detail::make_geometry(p);
        s.kind = p.kind;
        s.size = p.size;
        s.offset = p.offset;
        s.init_bounds();
        return s;
    }

    void place(const configuration& c) {
        model_.link_frames(c, frames_);
        for (std::size_t i = 0; i < robot_.size(); ++i) {
            robot_[i].tf = frames_[robot_link_[i]] * robot_offset_[i];
            robot_[i].update_bounds();
        }
    }

    [[nodiscard]] bool collides(const shape_pair& pr) {
        const auto& a = robot_[pr.i];
        const auto& b = pr.scene ? scene_[pr.j] : robot_[pr.j];
        if (!fcl_detail::may_touch(a, b)) return false;
        result_.clear();
        return fcl::collide(a.geometry.get(), a.tf, b.geometry.get(), b.tf, request_, result_) > 0;
    }

    Model model_;
    std::size_t link_count_ = 0;
    frames_type frames_{};
    std::vector<fcl_detail::placed> robot_;
    std::vector<std::size_t> robot_link_;
    std::vector<Eigen::Isometry3d> robot_offset_;
    std::vector<std::string> robot_name_;
    std::vector<fcl_detail::placed> scene_;
    std::vector<std::string> scene_name_; // owned: scene names may come from a file
    std::vector<shape_pair> pairs_;
    fcl::CollisionRequestd request_;
    fcl::CollisionResultd result_;
    std::size_t checks_ = 0;
    std::size_t last_hit_ = std::numeric_limits<std::size_t>::max();
};

} // namespace pcaprm::collision
