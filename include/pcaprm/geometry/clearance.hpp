#pragma once
// Clearance lower bounds: a number never above the distance between two placed convex solids
// (box, capsule, cylinder, sphere, or the convex hull of a point set: a mesh's vertices, whose
// hull holds the mesh, so its distance is never larger than the mesh's). The certified motion
// check (certified_motion.hpp) proves motions free with them.
//
// The bound is GJK's dual bound (Gilbert, Johnson, Keerthi 1988): for any direction v, every point
// of the Minkowski difference M = A - B lies on the far side of the plane through s(-v), M's
// support point against v, so dist(A, B) >= v . s(-v) / |v|. It holds for every v whatever the
// simplex arithmetic did; GJK only finds good v's. The loop stops as soon as the bound reaches
// `need` (the caller's question is "is the distance at least this?"), when it is within `tol` of
// the primal distance |v| (an upper bound), or after max_iterations. The support functions are
// exact, so the only error is the rounding of one dot product and one norm, which the returned
// value is lowered by (a relative 1e-12 and 1e-12 m).
//
// No allocation, no exceptions, no collision library.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "shapes.hpp"

namespace pcaprm::geometry::narrow {

// A placed convex solid: a primitive (kind, size, world pose: shapes.hpp's conventions) or, with
// kind mesh, the convex hull of `points` (in the pose's frame).
struct convex {
    shape_kind kind = shape_kind::sphere;
    const Eigen::Vector3d* size = nullptr;
    const Eigen::Isometry3d* tf = nullptr;
    const Eigen::Vector3d* points = nullptr;
    std::size_t count = 0;
};

namespace clearance_detail {

[[nodiscard]] inline Eigen::Vector3d support(const convex& s, const Eigen::Vector3d& d) noexcept {
    const Eigen::Isometry3d& tf = *s.tf;
    const Eigen::Matrix3d& r = tf.linear();
    const Eigen::Vector3d c = tf.translation();
    const Eigen::Vector3d& size = *s.size;
    switch (s.kind) {
    case shape_kind::box: {
        const Eigen::Vector3d l = r.transpose() * d;
        const Eigen::Vector3d h = 0.5 * size;
        return c + r * Eigen::Vector3d(l.x() < 0.0 ? -h.x() : h.x(), l.y() < 0.0 ? -h.y() : h.y(),
                                       l.z() < 0.0 ? -h.z() : h.z());
    }
    case shape_kind::sphere: {
        const double n = d.norm();
        return n > 0.0 ? Eigen::Vector3d(c + d * (size.x() / n)) : c;
    }
    case shape_kind::capsule: {
        const Eigen::Vector3d a = r.col(2);
        const double h = 0.5 * size.y();
        const Eigen::Vector3d end = c + (a.dot(d) < 0.0 ? -h : h) * a;
        const double n = d.norm();
        return n > 0.0 ? Eigen::Vector3d(end + d * (size.x() / n)) : end;
    }
    case shape_kind::cylinder: {
        const Eigen::Vector3d l = r.transpose() * d;
        const double n = std::hypot(l.x(), l.y());
        const double k = n > 0.0 ? size.x() / n : 0.0;
        const double h = 0.5 * size.y();
        return c + r * Eigen::Vector3d(l.x() * k, l.y() * k, l.z() < 0.0 ? -h : h);
    }
    case shape_kind::mesh: {
        const Eigen::Vector3d l = r.transpose() * d;
        std::size_t best = 0;
        double m = -std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < s.count; ++i) {
            const double x = s.points[i].dot(l);
            if (x > m) {
                m = x;
                best = i;
            }
        }
        return s.count ? Eigen::Vector3d(tf * s.points[best]) : c;
    }
    }
    return c;
}

// The closest point to the origin of the simplex w[0..n) (n = 1..4), with the sub-simplex that
// holds it written back to w (n updated). Returns false when the origin is inside a tetrahedron
// (or on a degenerate simplex's hull, which the caller treats as "no better direction").
class simplex {
public:
    std::array<Eigen::Vector3d, 4> w{};
    std::size_t n = 0;

    // v: the closest point. Returns false if the origin lies in the tetrahedron.
    bool closest(Eigen::Vector3d& v) noexcept {
        switch (n) {
        case 1:
            v = w[0];
            return true;
        case 2:
            v = segment(0, 1, true);
            return true;
        case 3:
            v = triangle(0, 1, 2, true);
            return true;
        default:
            return tetrahedron(v);
        }
    }

private:
    std::array<Eigen::Vector3d, 4> keep_{};

    void set(std::initializer_list<std::size_t> idx) noexcept {
        std::size_t k = 0;
        for (const std::size_t i : idx)
            keep_[k++] = w[i];
        for (std::size_t i = 0; i < k; ++i)
            w[i] = keep_[i];
        n = k;
    }

    Eigen::Vector3d segment(std::size_t ia, std::size_t ib, bool reduce) noexcept {
        const Eigen::Vector3d a = w[ia], b = w[ib];
        const Eigen::Vector3d ab = b - a;
        const double den = ab.squaredNorm();
        const double t = den > 0.0 ? -a.dot(ab) / den : 0.0;
        if (t <= 0.0) {
            if (reduce) set({ia});
            return a;
        }
        if (t >= 1.0) {
            if (reduce) set({ib});
            return b;
        }
        if (reduce) set({ia, ib});
        return a + t * ab;
    }

    // Ericson, Real-Time Collision Detection 5.1.5, with the point at the origin.
    Eigen::Vector3d triangle(std::size_t ia, std::size_t ib, std::size_t ic, bool reduce) noexcept {
        const Eigen::Vector3d a = w[ia], b = w[ib], c = w[ic];
        const Eigen::Vector3d ab = b - a, ac = c - a, ap = -a;
        const double d1 = ab.dot(ap), d2 = ac.dot(ap);
        if (d1 <= 0.0 && d2 <= 0.0) {
            if (reduce) set({ia});
            return a;
        }
        const Eigen::Vector3d bp = -b;
        const double d3 = ab.dot(bp), d4 = ac.dot(bp);
        if (d3 >= 0.0 && d4 <= d3) {
            if (reduce) set({ib});
            return b;
        }
        const double vc = d1 * d4 - d3 * d2;
        if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
            const double den = d1 - d3;
            const double t = den != 0.0 ? d1 / den : 0.0;
            if (reduce) set({ia, ib});
            return a + t * ab;
        }
        const Eigen::Vector3d cp = -c;
        const double d5 = ab.dot(cp), d6 = ac.dot(cp);
        if (d6 >= 0.0 && d5 <= d6) {
            if (reduce) set({ic});
            return c;
        }
        const double vb = d5 * d2 - d1 * d6;
        if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
            const double den = d2 - d6;
            const double t = den != 0.0 ? d2 / den : 0.0;
            if (reduce) set({ia, ic});
            return a + t * ac;
        }
        const double va = d3 * d6 - d5 * d4;
        if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
            const double den = (d4 - d3) + (d5 - d6);
            const double t = den != 0.0 ? (d4 - d3) / den : 0.0;
            if (reduce) set({ib, ic});
            return b + t * (c - b);
        }
        const double sum = va + vb + vc;
        if (!(sum != 0.0) || !std::isfinite(sum)) { // degenerate: the best of the edges
            const Eigen::Vector3d e1 = segment(ia, ib, false), e2 = segment(ia, ic, false),
                                  e3 = segment(ib, ic, false);
            const double n1 = e1.squaredNorm(), n2 = e2.squaredNorm(), n3 = e3.squaredNorm();
            if (n1 <= n2 && n1 <= n3) return segment(ia, ib, reduce);
            if (n2 <= n3) return segment(ia, ic, reduce);
            return segment(ib, ic, reduce);
        }
        const double denom = 1.0 / sum;
        const double v = vb * denom, ww = vc * denom;
        if (reduce) set({ia, ib, ic});
        return a + ab * v + ac * ww;
    }

    // Ericson 5.1.6: the origin outside a face's plane (on the side away from the fourth point)
    // may be closest to that face.
    bool tetrahedron(Eigen::Vector3d& v) noexcept {
        static constexpr std::array<std::array<std::size_t, 4>, 4> faces{
            {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 3, 2, 0}}};
        double best = std::numeric_limits<double>::infinity();
        int pick = -1;
        bool outside_any = false;
        for (int f = 0; f < 4; ++f) {
            const auto& i = faces[static_cast<std::size_t>(f)];
            const Eigen::Vector3d a = w[i[0]], b = w[i[1]], c = w[i[2]], d = w[i[3]];
            const Eigen::Vector3d nrm = (b - a).cross(c - a);
            const double sp = (-a).dot(nrm), sd = (d - a).dot(nrm);
            if (sd == 0.0) { // a flat tetrahedron: every face is a candidate
                outside_any = true;
            } else if (sp * sd >= 0.0) {
                continue; // the origin on the fourth point's side
            }
            outside_any = true;
            const Eigen::Vector3d q = triangle(i[0], i[1], i[2], false);
            if (q.squaredNorm() < best) {
                best = q.squaredNorm();
                pick = f;
            }
        }
        if (!outside_any || pick < 0) return false;
        const auto& i = faces[static_cast<std::size_t>(pick)];
        v = triangle(i[0], i[1], i[2], true);
        return true;
    }
};

} // namespace clearance_detail

struct clearance_result {
    double lower = 0.0; // never above the distance (0 when the solids may touch)
    double upper = std::numeric_limits<double>::infinity(); // |v|: a point pair this far apart
    int iterations = 0;
};

// A lower bound of dist(a, b): it stops at `need`, or within max(tol, rel_tol x the distance
// found) of the distance, or after max_iterations.
[[nodiscard]] inline clearance_result
clearance_lower_bound(const convex& a, const convex& b,
                      double need = std::numeric_limits<double>::infinity(), double tol = 1e-7,
                      int max_iterations = 48, double rel_tol = 0.0) noexcept {
    clearance_result out;
    clearance_detail::simplex s;
    Eigen::Vector3d v = a.tf->translation() - b.tf->translation();
    if (a.kind == shape_kind::mesh && a.count) v = *a.tf * a.points[0] - b.tf->translation();
    if (!(v.squaredNorm() > 0.0)) v = Eigen::Vector3d::UnitX();
    // v starts as a point of M, so |v| bounds the distance from above.
    v = clearance_detail::support(a, v) - clearance_detail::support(b, -v);
    double lower = 0.0;
    for (int it = 0; it < max_iterations; ++it) {
        out.iterations = it + 1;
        const double vv = v.squaredNorm();
        if (!(vv > 0.0) || !std::isfinite(vv)) break; // the origin in M: distance 0
        const double vn = std::sqrt(vv);
        out.upper = std::min(out.upper, vn);
        const Eigen::Vector3d w =
            clearance_detail::support(a, -v) - clearance_detail::support(b, v);
        // The dual bound, less its rounding.
        const double lb = v.dot(w) / vn;
        const double safe = lb - 1e-12 * (std::abs(lb) + w.norm()) - 1e-12;
        lower = std::max(lower, safe);
        if (lower >= need || out.upper - lower <= std::max(tol, rel_tol * out.upper)) break;
        // w no nearer than v: converged to rounding.
        if (vv - v.dot(w) <= 1e-14 * vv) break;
        s.w[s.n++] = w;
        if (!s.closest(v)) break; // the origin inside the simplex: touching
        if (s.n == 4) break;      // degenerate: keep the bound found so far
    }
    out.lower = std::max(0.0, lower);
    return out;
}

} // namespace pcaprm::geometry::narrow
