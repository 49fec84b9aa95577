#pragma once
// Displacement bounds: how far any point of a robot's collision body can move along a straight
// motion q -> q' of the configuration (the certified motion check's second half;
// collision/certified_motion.hpp).
//
// A robot that can be bounded describes its kinematic tree (the optional protocol member
// r.kinematic_tree(), concept has_kinematic_tree): per link, its parent, the constant transform
// to it and the joint's motion,
//
//     frame(link) = frame(parent) * origin * motion(theta),
//     motion(theta) = rotation by theta about `axis` through the link frame's origin (revolute),
//                     translation by theta along `axis` (prismatic), identity (fixed),
//
// and how fast theta can change: along any straight motion q -> q', over any part of it, theta's
// total variation is at most sum_k rate_k |q'_c(k) - q_c(k)| times the part's fraction (the rates:
// an arm joint mapped linearly from a control, a URDF mimic joint's |multiplier|, the SAH's
// principal motion directions, whose clamped linear map is Lipschitz with these constants).
//
// The bound (Schwarzer, Saha, Latombe 2005, section 4): a point p moved by revolute joints j at
// distances rho_j from their axes has |dp/dt| <= sum_j rho_j |dtheta_j/dt| (+ |dtheta_j/dt| for a
// prismatic joint), so it moves at most sum_j R_j TV(theta_j), with R_j >= rho_j over every
// configuration. R_j for a body on link k:
//   * j = k: the body's farthest point from the axis (vertices of a mesh or box; a capsule's
//     segment ends + radius; a cylinder's axis ends + radius; a sphere's centre + radius);
//   * j an ancestor: a ball that holds the body for every value of the joints between k and j
//     (a revolute joint sweeps a ball (c, r) into the ball about c's foot on the axis with radius
//     r + |c off the axis|; a prismatic one into (c + a (lo + hi) / 2, r + (hi - lo) / 2)), moved
//     into frame j by the origins: R_j = distance of its centre from axis j + its radius.
// A self pair moves relative to itself only by the joints below the two links' common ancestor
// (those above move both rigidly), so its row sums those joints only.
//
// All of it is data computed once; bound(row, dq) is a dot product. Every row is raised by a
// relative 1e-9 for the rounding of its sums. No collision library here.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "../error.hpp"
#include "../geometry/shapes.hpp"

namespace pcaprm::robots {

inline constexpr std::size_t no_parent = std::numeric_limits<std::size_t>::max();

enum class joint_motion : std::uint8_t { fixed, revolute, prismatic };

// theta's total variation per unit of |dq_c| (see the top).
struct joint_rate {
    std::size_t coordinate = 0;
    double rate = 0.0;
};

// One link of the kinematic tree (link i of link_frames).
struct tree_link {
    std::size_t parent = no_parent; // a link with a smaller index, or no_parent (the world)
    joint_motion motion = joint_motion::fixed;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity(); // parent frame (world: base) -> joint
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();          // unit, in the link's frame
    double lower = 0.0, upper = 0.0; // prismatic: theta's range (the ball sweep needs it)
    std::vector<joint_rate> rates;
};

// The optional protocol member: a robot that provides it gets certified motions.
template <class R>
concept has_kinematic_tree = requires(const R& r) {
    { r.kinematic_tree() } -> std::convertible_to<std::vector<tree_link>>;
};

namespace motion_detail {

// Distance of p from the line through the origin along unit a.
[[nodiscard]] inline double axis_distance(const Eigen::Vector3d& p,
                                          const Eigen::Vector3d& a) noexcept {
    return (p - p.dot(a) * a).norm();
}

// A ball (centre in the shape's link frame, radius) that holds the shape.
struct ball {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    double r = 0.0;
};

[[nodiscard]] inline ball bounding_ball(const geometry::primitive& p) {
    using geometry::shape_kind;
    ball b;
    b.c = p.pose.translation();
    const Eigen::Vector3d& s = p.size;
    switch (p.kind) {
    case shape_kind::box:
        b.r = 0.5 * s.norm();
        break;
    case shape_kind::capsule:
        b.r = 0.5 * s.y() + s.x();
        break;
    case shape_kind::cylinder:
        b.r = std::hypot(0.5 * s.y(), s.x());
        break;
    case shape_kind::sphere:
        b.r = s.x();
        break;
    case shape_kind::mesh: {
        b.c = p.pose * p.offset;
        double r2 = 0.0;
        if (p.mesh)
            for (const auto& v : p.mesh->vertices)
                r2 = std::max(r2, (p.pose * v - b.c).squaredNorm());
        b.r = std::sqrt(r2);
        break;
    }
    }
    return b;
}

// The farthest point of the shape (link frame) from the line through the origin along a.
[[nodiscard]] inline double farthest_from_axis(const geometry::primitive& p,
                                               const Eigen::Vector3d& a) {
    using geometry::shape_kind;
    const auto& s = p.size;
    switch (p.kind) {
    case shape_kind::box: { // the distance from a line is convex: a corner is farthest
        double m = 0.0;
        for (int k = 0; k < 8; ++k) {
            const Eigen::Vector3d corner((k & 1 ? 0.5 : -0.5) * s.x(), (k & 2 ? 0.5 : -0.5) * s.y(),
                                         (k & 4 ? 0.5 : -0.5) * s.z());
            m = std::max(m, axis_distance(p.pose * corner, a));
        }
        return m;
    }
    case shape_kind::capsule:
    case shape_kind::cylinder: { // every point is within the radius of its axis segment
        const Eigen::Vector3d e(0.0, 0.0, 0.5 * s.y());
        return std::max(axis_distance(p.pose * e, a), axis_distance(p.pose * (-e), a)) + s.x();
    }
    case shape_kind::sphere:
        return axis_distance(p.pose.translation(), a) + s.x();
    case shape_kind::mesh: { // the convex hull's farthest point is a vertex
        double m = 0.0;
        if (p.mesh)
            for (const auto& v : p.mesh->vertices)
                m = std::max(m, axis_distance(p.pose * v, a));
        return m;
    }
    }
    return 0.0;
}

} // namespace motion_detail

// Displacement bounds of a robot's collision bodies, computed once from its kinematic tree.
class displacement_bound {
public:
    displacement_bound() = default;

    // tree: one entry per link; dof: the configuration's size; shapes: the bodies (link, shape in
    // the link frame), in the order the rows are wanted. Throws on a malformed tree.
    displacement_bound(const std::vector<tree_link>& tree, std::size_t dof,
                       const std::vector<geometry::link_shape>& shapes)
        : dof_(dof), tree_(tree) {
        for (std::size_t i = 0; i < tree_.size(); ++i) {
            const auto& l = tree_[i];
            if (l.parent != no_parent && l.parent >= i)
                throw error(errc::invalid_parameter,
                            "kinematic tree: link " + std::to_string(i) +
                                " has a parent that does not come before it");
            for (const auto& r : l.rates)
                if (r.coordinate >= dof || !(std::isfinite(r.rate) && r.rate >= 0.0))
                    throw error(errc::invalid_parameter,
                                "kinematic tree: link " + std::to_string(i) + " has a bad rate");
            if (l.motion == joint_motion::prismatic &&
                !(std::isfinite(l.lower) && std::isfinite(l.upper) && l.lower <= l.upper))
                throw error(errc::invalid_parameter, "kinematic tree: link " + std::to_string(i) +
                                                         " is prismatic without a finite range");
        }
        for (const auto& s : shapes) {
            if (s.link >= tree_.size())
                throw error(errc::invalid_parameter, "displacement bound: collision shape '" +
                                                         s.shape.name + "' on a link out of range");
            link_.push_back(s.link);
            contributions_.push_back(contributions(s));
            rows_.push_back(row_of(contributions_.back(), no_parent));
        }
    }

    [[nodiscard]] std::size_t dof() const noexcept { return dof_; }
    [[nodiscard]] std::size_t shape_count() const noexcept { return rows_.size(); }

    // Shape s's row: no point of it moves more than row . |dq| in the world.
    [[nodiscard]] const std::vector<double>& row(std::size_t s) const { return rows_[s]; }

    // Shapes s and t: no point of one moves more than row . |dq| relative to any point of the
    // other (only the joints below their links' common ancestor count).
    [[nodiscard]] std::vector<double> pair_row(std::size_t s, std::size_t t) const {
        const std::size_t a = common_ancestor(link_[s], link_[t]);
        std::vector<double> r = row_of(contributions_[s], a);
        const std::vector<double> u = row_of(contributions_[t], a);
        for (std::size_t c = 0; c < dof_; ++c)
            r[c] += u[c];
        return r;
    }

    // The chain of shape s, from its own link up to the root: per link, the link index and R_j
    // (the configuration-independent radius; 0 for a fixed joint, 1 for a prismatic one).
    struct chain_link {
        std::size_t link;
        double radius;
    };
    [[nodiscard]] std::vector<chain_link> chain(std::size_t s) const {
        std::vector<chain_link> out;
        for (const auto& c : contributions_[s])
            out.push_back({c.link, c.radius});
        return out;
    }
    // How many links of shape s's chain lie strictly below the common ancestor of shapes s and t
    // (the part of the chain that moves s relative to t).
    [[nodiscard]] std::size_t chain_below_common(std::size_t s, std::size_t t) const {
        const std::size_t a = common_ancestor(link_[s], link_[t]);
        std::size_t k = 0;
        for (const auto& c : contributions_[s]) {
            if (c.link == a) break;
            ++k;
        }
        return k;
    }
    [[nodiscard]] const std::vector<tree_link>& tree() const noexcept { return tree_; }
    // A ball around shape s in its link's frame.
    [[nodiscard]] static motion_detail::ball shape_ball(const geometry::primitive& p) {
        return motion_detail::bounding_ball(p);
    }

    // row . |dq|, dq = q' - q.
    template <class Row, class Delta>
    [[nodiscard]] static double bound(const Row& row, const Delta& dq) noexcept {
        double m = 0.0;
        for (std::size_t c = 0; c < row.size(); ++c)
            m += row[c] * std::abs(dq[static_cast<Eigen::Index>(c)]);
        return m;
    }

private:
    struct contribution {
        std::size_t link; // a link of the chain from the shape's link up to the root
        double radius;    // R_j (revolute), 1 (prismatic), 0 (fixed)
    };

    [[nodiscard]] std::vector<contribution> contributions(const geometry::link_shape& s) const {
        std::vector<contribution> out;
        motion_detail::ball b = motion_detail::bounding_ball(s.shape);
        bool own = true;
        for (std::size_t j = s.link; j != no_parent; j = tree_[j].parent) {
            const tree_link& l = tree_[j];
            const Eigen::Vector3d a = l.axis.normalized();
            if (l.motion == joint_motion::revolute) {
                const double r = own ? motion_detail::farthest_from_axis(s.shape, a)
                                     : motion_detail::axis_distance(b.c, a) + b.r;
                out.push_back({j, r});
                const Eigen::Vector3d foot = b.c.dot(a) * a;
                b.r += (b.c - foot).norm();
                b.c = foot;
            } else if (l.motion == joint_motion::prismatic) {
                out.push_back({j, 1.0});
                b.c += a * (0.5 * (l.lower + l.upper));
                b.r += 0.5 * (l.upper - l.lower);
            } else {
                out.push_back({j, 0.0}); // on the chain, so that pair_row stops at it
            }
            b.c = l.origin * b.c;
            own = false;
        }
        return out;
    }

    // The row of the joints strictly below link `stop` (no_parent: every joint).
    [[nodiscard]] std::vector<double> row_of(const std::vector<contribution>& cs,
                                             std::size_t stop) const {
        std::vector<double> r(dof_, 0.0);
        for (const auto& c : cs) {
            if (c.link == stop) break; // the chain runs up from the shape's link
            if (tree_[c.link].motion == joint_motion::fixed) continue;
            for (const auto& jr : tree_[c.link].rates)
                r[jr.coordinate] += c.radius * jr.rate;
        }
        for (auto& x : r)
            x *= 1.0 + 1e-9;
        return r;
    }

    [[nodiscard]] std::size_t common_ancestor(std::size_t a, std::size_t b) const {
        // Links come after their parents: walk the larger index up.
        while (a != b) {
            if (a == no_parent || b == no_parent) return no_parent;
            if (a > b)
                a = tree_[a].parent;
            else
                b = tree_[b].parent;
        }
        return a;
    }

    std::size_t dof_ = 0;
    std::vector<tree_link> tree_;
    std::vector<std::size_t> link_;
    std::vector<std::vector<contribution>> contributions_;
    std::vector<std::vector<double>> rows_;
};

} // namespace pcaprm::robots
