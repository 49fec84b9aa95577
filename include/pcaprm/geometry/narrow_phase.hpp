#pragma once
// An exact narrow phase for primitive pairs without a collision library: whether two placed
// shapes (box, capsule, cylinder, sphere; shapes.hpp's sizes and axes) share a point. The FCL
// checker uses it in its `analytic` narrow phase (fcl_checker.hpp) and calls FCL for what it
// leaves undecided.
//
//   sphere, capsule pairs   closest points of two points / segments (radii added);
//   box with sphere/capsule the squared distance of a point or segment to the box, in its frame:
//                           piecewise quadratic in the segment's parameter, minimised exactly on
//                           each piece between the box's slab planes;
//   box-box                 the separating axis test (15 axes; Ericson, Real-Time Collision
//                           Detection 4.4.1), |R| raised by 1e-12 so that parallel edges cannot
//                           make a near-zero axis separate what touches;
//   cylinder-sphere         the point's radial and axial distances to the solid cylinder;
//   cylinder with box, capsule or cylinder
//                           a boolean GJK on the exact support functions (no tolerance: a support
//                           point behind its direction separates; the origin in a simplex of
//                           Minkowski-difference points touches), at most 64 iterations;
//   meshes, a GJK that has not decided in 64 iterations or reaches a degenerate simplex:
//                           undecided, for the caller to settle (the FCL checker calls FCL).
//
// Touching counts as intersecting, as FCL counts it. No allocation, no exceptions.
#include "shapes.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace pcaprm::geometry::narrow {

enum class verdict : std::uint8_t { apart, touching, undecided };

// A shape as placed in the world: its kind, size (shapes.hpp) and pose.
struct solid {
    shape_kind kind;
    const Eigen::Vector3d& size;
    const Eigen::Isometry3d& tf;
};

// ---------------------------------------------------------------------------------------------
// Distances

// Squared distance between segments p1-q1 and p2-q2 (Ericson 5.1.9).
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

// Squared distance of a point (box frame) to the box |x_i| <= h_i.
[[nodiscard]] inline double point_box_distance2(const Eigen::Vector3d& p,
                                                const Eigen::Vector3d& h) noexcept {
    return (p.cwiseAbs() - h).cwiseMax(0.0).squaredNorm();
}

// Squared distance of the segment p0-p1 (box frame) to the box |x_i| <= h_i. The distance along
// the segment is convex and, between the parameters where the segment crosses a slab plane
// x_i = +-h_i, a sum of squares of linear functions: its minimum on each piece is closed-form;
// each candidate is evaluated with the exact point-box distance.
[[nodiscard]] inline double segment_box_distance2(const Eigen::Vector3d& p0,
                                                  const Eigen::Vector3d& p1,
                                                  const Eigen::Vector3d& h) noexcept {
    const Eigen::Vector3d d = p1 - p0;
    std::array<double, 8> ts{};
    std::size_t n = 0;
    ts[n++] = 0.0;
    ts[n++] = 1.0;
    for (int i = 0; i < 3; ++i) {
        if (d(i) == 0.0) continue;
        for (const double s : {-h(i), h(i)}) {
            const double t = (s - p0(i)) / d(i);
            if (t > 0.0 && t < 1.0) ts[n++] = t;
        }
    }
    for (std::size_t i = 1; i < n; ++i) // insertion sort: at most 8 values
        for (std::size_t j = i; j > 0 && ts[j] < ts[j - 1]; --j)
            std::swap(ts[j], ts[j - 1]);
    double best = std::min(point_box_distance2(p0, h), point_box_distance2(p1, h));
    for (std::size_t k = 0; k + 1 < n; ++k) {
        const double ta = ts[k], tb = ts[k + 1];
        if (!(ta < tb)) continue;
        // The axes outside their slab in the middle of the piece are outside on all of it.
        const double tm = 0.5 * (ta + tb);
        double a2 = 0.0, ab = 0.0;
        for (int i = 0; i < 3; ++i) {
            const double x = p0(i) + tm * d(i);
            double alpha = 0.0, beta = 0.0;
            if (x > h(i)) {
                alpha = p0(i) - h(i);
                beta = d(i);
            } else if (x < -h(i)) {
                alpha = -p0(i) - h(i);
                beta = -d(i);
            } else {
                continue;
            }
            a2 += beta * beta;
            ab += alpha * beta;
        }
        const double t = a2 > 0.0 ? std::clamp(-ab / a2, ta, tb) : tm;
        best = std::min(best, point_box_distance2(p0 + t * d, h));
    }
    return best;
}

// Squared distance of a point (cylinder frame: axis z, |z| <= half) to the solid cylinder.
[[nodiscard]] inline double point_cylinder_distance2(const Eigen::Vector3d& p, double radius,
                                                     double half) noexcept {
    const double rho = std::hypot(p.x(), p.y());
    const double dr = std::max(rho - radius, 0.0), dz = std::max(std::abs(p.z()) - half, 0.0);
    return dr * dr + dz * dz;
}

// ---------------------------------------------------------------------------------------------
// Pair tests

namespace detail {

[[nodiscard]] inline Eigen::Vector3d axis_of(const solid& s) noexcept {
    return s.tf.linear().col(2);
}
[[nodiscard]] inline double half_length(const solid& s) noexcept {
    return 0.5 * s.size.y();
}

// The segment of a capsule or cylinder (its axis between the cap centres), world frame.
[[nodiscard]] inline std::pair<Eigen::Vector3d, Eigen::Vector3d>
segment_of(const solid& s) noexcept {
    const Eigen::Vector3d d = axis_of(s) * half_length(s);
    const Eigen::Vector3d c = s.tf.translation();
    return {c - d, c + d};
}

[[nodiscard]] inline Eigen::Vector3d to_local(const solid& s, const Eigen::Vector3d& p) noexcept {
    return s.tf.linear().transpose() * (p - s.tf.translation());
}

[[nodiscard]] inline verdict of(bool touching) noexcept {
    return touching ? verdict::touching : verdict::apart;
}

// Box-box separating axis test, Ericson 4.4.1.
[[nodiscard]] inline bool boxes_overlap(const solid& a, const solid& b) noexcept {
    constexpr double eps = 1e-12;
    const Eigen::Vector3d ha = 0.5 * a.size, hb = 0.5 * b.size;
    const Eigen::Matrix3d& ra = a.tf.linear();
    const Eigen::Matrix3d& rb = b.tf.linear();
    const Eigen::Matrix3d r = ra.transpose() * rb;
    const Eigen::Matrix3d ar = r.cwiseAbs().array() + eps;
    const Eigen::Vector3d t = ra.transpose() * (b.tf.translation() - a.tf.translation());
    for (int i = 0; i < 3; ++i)
        if (std::abs(t(i)) > ha(i) + hb.dot(ar.row(i))) return false;
    for (int j = 0; j < 3; ++j)
        if (std::abs(t.dot(r.col(j))) > ha.dot(ar.col(j)) + hb(j)) return false;
    for (int i = 0; i < 3; ++i) {
        const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
        for (int j = 0; j < 3; ++j) {
            const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            const double ra_ = ha(i1) * ar(i2, j) + ha(i2) * ar(i1, j);
            const double rb_ = hb(j1) * ar(i, j2) + hb(j2) * ar(i, j1);
            if (std::abs(t(i2) * r(i1, j) - t(i1) * r(i2, j)) > ra_ + rb_) return false;
        }
    }
    return true;
}

// Support point of a solid in direction d (world frame; d need not be unit, may be zero).
[[nodiscard]] inline Eigen::Vector3d support(const solid& s, const Eigen::Vector3d& d) noexcept {
    const Eigen::Vector3d c = s.tf.translation();
    const Eigen::Matrix3d& r = s.tf.linear();
    switch (s.kind) {
    case shape_kind::box: {
        const Eigen::Vector3d l = r.transpose() * d;
        const Eigen::Vector3d h = 0.5 * s.size;
        const Eigen::Vector3d v(l.x() < 0.0 ? -h.x() : h.x(), l.y() < 0.0 ? -h.y() : h.y(),
                                l.z() < 0.0 ? -h.z() : h.z());
        return c + r * v;
    }
    case shape_kind::sphere: {
        const double n = d.norm();
        return n > 0.0 ? Eigen::Vector3d(c + d * (s.size.x() / n)) : c;
    }
    case shape_kind::capsule: {
        const Eigen::Vector3d a = r.col(2);
        const double n = d.norm();
        const Eigen::Vector3d end = c + (a.dot(d) < 0.0 ? -half_length(s) : half_length(s)) * a;
        return n > 0.0 ? Eigen::Vector3d(end + d * (s.size.x() / n)) : end;
    }
    case shape_kind::cylinder: {
        // In the cylinder's frame, so that the rim point is exactly off the axis even when d is
        // nearly parallel to it (d - (d.a) a loses the perpendicular part to rounding there).
        const Eigen::Vector3d l = r.transpose() * d;
        const double n = std::hypot(l.x(), l.y());
        const double k = n > 0.0 ? s.size.x() / n : 0.0;
        return c + r * Eigen::Vector3d(l.x() * k, l.y() * k,
                                       l.z() < 0.0 ? -half_length(s) : half_length(s));
    }
    case shape_kind::mesh:
        break;
    }
    return c;
}

// Boolean GJK on the Minkowski difference a - b. The simplex is kept newest first; the case
// analysis is the usual one (Casey Muratori's; winter.dev's write-up), with no tolerance: a
// support point strictly behind its direction separates, an origin on or in the simplex
// touches. A degenerate direction (the origin on the line of an edge) or 64 iterations without
// a decision leave the pair undecided.
class gjk {
public:
    gjk(const solid& a, const solid& b) noexcept : a_(a), b_(b) {}

    [[nodiscard]] verdict run() noexcept {
        Eigen::Vector3d d = a_.tf.translation() - b_.tf.translation();
        if (!(d.squaredNorm() > 0.0)) d = Eigen::Vector3d::UnitX();
        p_[0] = point(d);
        n_ = 1;
        if (p_[0].dot(d) < 0.0) return verdict::apart;
        d = -p_[0];
        for (int it = 0; it < 64; ++it) {
            // A zero direction: the origin on the line of an edge. Any other direction is only a
            // search direction: the verdicts below are proofs whatever it is.
            if (!(d.squaredNorm() > 0.0) || !d.allFinite()) return verdict::undecided;
            const Eigen::Vector3d s = point(d);
            if (s.dot(d) < 0.0) return verdict::apart;
            for (std::size_t k = n_; k > 0; --k)
                p_[k] = p_[k - 1];
            p_[0] = s;
            ++n_;
            if (next(d)) return verdict::touching;
        }
        return verdict::undecided;
    }

private:
    [[nodiscard]] Eigen::Vector3d point(const Eigen::Vector3d& d) const noexcept {
        return support(a_, d) - support(b_, -d);
    }
    [[nodiscard]] static bool same(const Eigen::Vector3d& x, const Eigen::Vector3d& y) noexcept {
        return x.dot(y) > 0.0;
    }

    bool line(Eigen::Vector3d& d) noexcept {
        const Eigen::Vector3d a = p_[0], b = p_[1];
        const Eigen::Vector3d ab = b - a, ao = -a;
        if (same(ab, ao)) {
            d = ab.cross(ao).cross(ab);
        } else {
            n_ = 1;
            d = ao;
        }
        return false;
    }

    bool triangle(Eigen::Vector3d& d) noexcept {
        const Eigen::Vector3d a = p_[0], b = p_[1], c = p_[2];
        const Eigen::Vector3d ab = b - a, ac = c - a, ao = -a;
        const Eigen::Vector3d abc = ab.cross(ac);
        if (same(abc.cross(ac), ao)) {
            if (same(ac, ao)) {
                p_[1] = c;
                n_ = 2;
                d = ac.cross(ao).cross(ac);
                return false;
            }
            n_ = 2; // a, b
            return line(d);
        }
        if (same(ab.cross(abc), ao)) {
            n_ = 2; // a, b
            return line(d);
        }
        const double side = abc.dot(ao);
        if (side > 0.0) {
            d = abc;
        } else if (side < 0.0) {
            p_[1] = c;
            p_[2] = b;
            d = -abc;
        } else {
            return true; // the origin in the triangle
        }
        return false;
    }

    bool tetrahedron(Eigen::Vector3d& d) noexcept {
        const Eigen::Vector3d a = p_[0], b = p_[1], c = p_[2], dd = p_[3];
        const Eigen::Vector3d ab = b - a, ac = c - a, ad = dd - a, ao = -a;
        const Eigen::Vector3d abc = ab.cross(ac), acd = ac.cross(ad), adb = ad.cross(ab);
        if (same(abc, ao)) {
            n_ = 3; // a, b, c
            return triangle(d);
        }
        if (same(acd, ao)) {
            p_[1] = c;
            p_[2] = dd;
            n_ = 3;
            return triangle(d);
        }
        if (same(adb, ao)) {
            p_[1] = dd;
            p_[2] = b;
            n_ = 3;
            return triangle(d);
        }
        return true;
    }

    bool next(Eigen::Vector3d& d) noexcept {
        switch (n_) {
        case 2:
            return line(d);
        case 3:
            return triangle(d);
        default:
            return tetrahedron(d);
        }
    }

    const solid& a_;
    const solid& b_;
    std::array<Eigen::Vector3d, 4> p_{};
    std::size_t n_ = 0;
};

// The tests with a first; callers order the pair (intersect below).
[[nodiscard]] inline verdict ordered(const solid& a, const solid& b) noexcept {
    using k = shape_kind;
    switch (a.kind) {
    case k::sphere: {
        const Eigen::Vector3d c = a.tf.translation();
        const double r = a.size.x();
        switch (b.kind) {
        case k::sphere: {
            const double rr = r + b.size.x();
            return of((c - b.tf.translation()).squaredNorm() <= rr * rr);
        }
        case k::capsule: {
            const auto [p, q] = segment_of(b);
            const double rr = r + b.size.x();
            return of(segment_distance2(c, c, p, q) <= rr * rr);
        }
        case k::box:
            return of(point_box_distance2(to_local(b, c), 0.5 * b.size) <= r * r);
        case k::cylinder:
            return of(point_cylinder_distance2(to_local(b, c), b.size.x(), half_length(b)) <=
                      r * r);
        case k::mesh:
            break;
        }
        break;
    }
    case k::capsule: {
        const auto [p, q] = segment_of(a);
        const double r = a.size.x();
        switch (b.kind) {
        case k::capsule: {
            const auto [p2, q2] = segment_of(b);
            const double rr = r + b.size.x();
            return of(segment_distance2(p, q, p2, q2) <= rr * rr);
        }
        case k::box:
            return of(segment_box_distance2(to_local(b, p), to_local(b, q), 0.5 * b.size) <= r * r);
        case k::cylinder:
            return gjk(a, b).run();
        default:
            break;
        }
        break;
    }
    case k::box:
        if (b.kind == k::box) return of(boxes_overlap(a, b));
        if (b.kind == k::cylinder) return gjk(a, b).run();
        break;
    case k::cylinder:
        if (b.kind == k::cylinder) return gjk(a, b).run();
        break;
    case k::mesh:
        break;
    }
    return verdict::undecided;
}

// Rank of a kind in the order of `ordered`'s first argument.
[[nodiscard]] constexpr int rank(shape_kind k) noexcept {
    switch (k) {
    case shape_kind::sphere:
        return 0;
    case shape_kind::capsule:
        return 1;
    case shape_kind::box:
        return 2;
    case shape_kind::cylinder:
        return 3;
    case shape_kind::mesh:
        return 4;
    }
    return 4;
}

} // namespace detail

// Whether a and b share a point: apart, touching, or undecided (a mesh; a GJK that did not
// decide). Symmetric in a and b.
[[nodiscard]] inline verdict intersect(const solid& a, const solid& b) noexcept {
    return detail::rank(a.kind) <= detail::rank(b.kind) ? detail::ordered(a, b)
                                                        : detail::ordered(b, a);
}

} // namespace pcaprm::geometry::narrow
