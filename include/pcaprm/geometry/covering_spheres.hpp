#pragma once
// Covering spheres: for any collision shape (shapes.hpp), a binary tree of spheres in its own
// frame, fitted once at load time. The root holds the whole shape; each node holds a part of it
// and its two children the two halves of that part; the leaves (cover_options::leaves, default
// 512 for a mesh, 64 for a primitive) are the finest level. Every level's union contains the
// shape.
//
// The guarantee holds by construction, not by sampling:
//   mesh      every triangle lies in a sphere of each level. A sphere holds a triangle when it
//             holds its three vertices (a ball is convex), so a node's radius is its farthest
//             vertex. Triangles are first halved at their longest edge until their edges are
//             short against a leaf's share of the surface (halving only shortens the distances),
//             then cut at the median of their centroids along the longest extent;
//   box       halved along its longest side; a node is its cell's circumscribed sphere;
//   capsule   the segment halved; a piece of half-length h lies in the sphere at its middle of
//             radius r + h;
//   cylinder  the same, radius sqrt(r^2 + h^2);
//   sphere    itself.
// Every radius is rounded up (relative 1e-12) and raised by cover_options::margin (default 1 nm)
// so that the rounding of placing a centre in the world (|x| <= 1e6 m: errors below 1e-9 m)
// cannot let a sphere slip off its part. A mesh counts as its triangles (the surface FCL tests);
// a primitive as the solid.
//
// spheres_apart() is the sphere tier of a pair test: descend wherever spheres touch; no touching
// leaf proves the pair apart. tests/test_covering_spheres.cpp checks the guarantee on every
// shipped body (mesh vertices and points on every triangle's edges and faces; random points of
// each primitive's solid: on a root-to-leaf path of spheres that all hold them), and the tier's
// verdicts against the exact checker's. fit_of() reports the fit's tightness.
#include "narrow_phase.hpp"
#include "shapes.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <string>
#include <vector>

#include "../error.hpp"

namespace pcaprm::geometry {

struct sphere {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double radius = 0.0;
};

struct cover_options {
    std::size_t leaves = 512; // a mesh's spheres at the finest level (at most; a power of two)
    std::size_t primitive_leaves = 64; // a box's, capsule's or cylinder's (their pair tests are
                                       // exact anyway: the spheres only meet meshes)
    double margin = 1e-9;              // added to every radius [m]
};

// A binary tree of spheres, nodes[0] the root (the bound). A node holds a part of the shape (for
// a mesh: pieces of its triangles), its two children (nodes[child], nodes[child + 1]) the two
// halves of that part; a leaf has child == 0.
struct sphere_node {
    sphere s;
    std::uint32_t child = 0;
};

struct sphere_cover {
    std::vector<sphere_node> nodes;

    [[nodiscard]] const sphere& bound() const noexcept { return nodes.front().s; }
    // The spheres of depth d (leaves above it count at their own depth: each level's union
    // contains the shape).
    [[nodiscard]] std::vector<sphere> level(std::size_t d) const {
        std::vector<sphere> out;
        collect(0, d, out);
        return out;
    }
    [[nodiscard]] std::vector<sphere> leaves() const { return level(64); }
    [[nodiscard]] std::size_t depth() const noexcept { return depth_of(0); }

private:
    void collect(std::uint32_t n, std::size_t d, std::vector<sphere>& out) const {
        if (d == 0 || nodes[n].child == 0) {
            out.push_back(nodes[n].s);
            return;
        }
        collect(nodes[n].child, d - 1, out);
        collect(nodes[n].child + 1, d - 1, out);
    }
    [[nodiscard]] std::size_t depth_of(std::uint32_t n) const noexcept {
        if (nodes[n].child == 0) return 0;
        return 1 + std::max(depth_of(nodes[n].child), depth_of(nodes[n].child + 1));
    }
};

namespace cover_detail {

[[nodiscard]] inline double round_up(double r, double margin) noexcept {
    return r * (1.0 + 1e-12) + margin;
}

// The smaller of two spheres around points: centred at their box's middle or at their mean.
template <class Points>
[[nodiscard]] sphere enclosing(const Points& pts, double margin) {
    Eigen::Vector3d lo = pts.front(), hi = pts.front(), mean = Eigen::Vector3d::Zero();
    for (const auto& p : pts) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
        mean += p;
    }
    mean /= static_cast<double>(pts.size());
    const auto radius_at = [&](const Eigen::Vector3d& c) {
        double r2 = 0.0;
        for (const auto& p : pts)
            r2 = std::max(r2, (p - c).squaredNorm());
        return std::sqrt(r2);
    };
    const Eigen::Vector3d mid = 0.5 * (lo + hi);
    const double rm = radius_at(mid), ra = radius_at(mean);
    return rm <= ra ? sphere{mid, round_up(rm, margin)} : sphere{mean, round_up(ra, margin)};
}

using triangle = std::array<Eigen::Vector3d, 3>;

// Triangles halved at the midpoint of their longest edge (slivers are cut across, not into
// four), the longest first, until every edge is at most max_edge or there are `budget` pieces:
// then the pieces are as even as the budget allows, all still covered.
[[nodiscard]] inline std::vector<triangle> pieces(const triangle_mesh& m, double max_edge,
                                                  std::size_t budget) {
    struct piece {
        double longest2;
        triangle t;
        bool operator<(const piece& o) const noexcept { return longest2 < o.longest2; }
    };
    const auto make = [](const triangle& t) {
        return piece{std::max({(t[1] - t[2]).squaredNorm(), (t[2] - t[0]).squaredNorm(),
                               (t[0] - t[1]).squaredNorm()}),
                     t};
    };
    std::vector<piece> heap;
    heap.reserve(std::max(budget, m.triangles.size()) + 1);
    for (const auto& t : m.triangles)
        heap.push_back(make({m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]}));
    std::make_heap(heap.begin(), heap.end());
    const double e2 = max_edge * max_edge;
    while (!heap.empty() && heap.front().longest2 > e2 && heap.size() < budget) {
        std::pop_heap(heap.begin(), heap.end());
        const triangle t = heap.back().t;
        heap.pop_back();
        std::size_t k = 0; // the vertex opposite the longest edge
        double best = -1.0;
        for (std::size_t i = 0; i < 3; ++i) {
            const double l = (t[(i + 1) % 3] - t[(i + 2) % 3]).squaredNorm();
            if (l > best) {
                best = l;
                k = i;
            }
        }
        const Eigen::Vector3d& a = t[k];
        const Eigen::Vector3d& b = t[(k + 1) % 3];
        const Eigen::Vector3d& c = t[(k + 2) % 3];
        const Eigen::Vector3d mid = 0.5 * (b + c);
        heap.push_back(make({a, b, mid}));
        std::push_heap(heap.begin(), heap.end());
        heap.push_back(make({a, mid, c}));
        std::push_heap(heap.begin(), heap.end());
    }
    std::vector<triangle> out;
    out.reserve(heap.size());
    for (const auto& p : heap)
        out.push_back(p.t);
    return out;
}

[[nodiscard]] inline sphere of_pieces(const std::vector<triangle>& ts, std::size_t begin,
                                      std::size_t end, double margin) {
    std::vector<Eigen::Vector3d> pts;
    pts.reserve(3 * (end - begin));
    for (std::size_t i = begin; i < end; ++i)
        pts.insert(pts.end(), ts[i].begin(), ts[i].end());
    return enclosing(pts, margin);
}

// Node n holds pieces [begin, end): its sphere, then (while leaves are left and there are two
// pieces) two children from a cut at the median of the centroids along their longest extent.
// cs[i] is piece i's centroid, kept in step with ts.
inline void build(std::vector<triangle>& ts, std::vector<Eigen::Vector3d>& cs, std::size_t begin,
                  std::size_t end, std::size_t leaves, std::uint32_t n,
                  std::vector<sphere_node>& nodes, std::vector<std::uint32_t>& order,
                  double margin) {
    nodes[n].s = of_pieces(ts, begin, end, margin);
    if (leaves <= 1 || end - begin <= 1) return;
    Eigen::Vector3d lo = cs[begin], hi = lo;
    for (std::size_t i = begin; i < end; ++i) {
        lo = lo.cwiseMin(cs[i]);
        hi = hi.cwiseMax(cs[i]);
    }
    Eigen::Index axis = 0;
    (hi - lo).maxCoeff(&axis);
    const std::size_t mid = begin + (end - begin) / 2;
    // Select on indices, then permute both arrays.
    order.resize(end - begin);
    std::iota(order.begin(), order.end(), static_cast<std::uint32_t>(begin));
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(mid - begin),
                     order.end(), [&](std::uint32_t x, std::uint32_t y) {
                         return cs[x](axis) < cs[y](axis) || (cs[x](axis) == cs[y](axis) && x < y);
                     });
    {
        std::vector<triangle> t2;
        std::vector<Eigen::Vector3d> c2;
        t2.reserve(order.size());
        c2.reserve(order.size());
        for (const std::uint32_t i : order) {
            t2.push_back(ts[i]);
            c2.push_back(cs[i]);
        }
        std::copy(t2.begin(), t2.end(), ts.begin() + static_cast<std::ptrdiff_t>(begin));
        std::copy(c2.begin(), c2.end(), cs.begin() + static_cast<std::ptrdiff_t>(begin));
    }
    const auto c = static_cast<std::uint32_t>(nodes.size());
    nodes[n].child = c;
    nodes.resize(nodes.size() + 2);
    build(ts, cs, begin, mid, leaves / 2, c, nodes, order, margin);
    build(ts, cs, mid, end, leaves - leaves / 2, c + 1, nodes, order, margin);
}

[[nodiscard]] inline sphere_cover mesh_cover(const triangle_mesh& m, const cover_options& opt) {
    const double size = 2.0 * enclosing(m.vertices, 0.0).radius;
    // Pieces far smaller than a leaf's part of the surface (its area / leaves, a quarter of that
    // patch's side): about 32 pieces a leaf, so the leaves hardly stick out of their parts.
    double area = 0.0;
    for (const auto& t : m.triangles)
        area +=
            0.5 *
            (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).norm();
    const double patch = std::sqrt(area / static_cast<double>(opt.leaves));
    auto ts = pieces(m, std::max(0.25 * patch, 1e-6 * size), m.triangles.size() + 64 * opt.leaves);
    sphere_cover out;
    out.nodes.reserve(2 * std::min(opt.leaves, ts.size()));
    out.nodes.resize(1);
    std::vector<Eigen::Vector3d> cs;
    cs.reserve(ts.size());
    for (const auto& t : ts)
        cs.push_back((t[0] + t[1] + t[2]) / 3.0);
    std::vector<std::uint32_t> order;
    build(ts, cs, 0, ts.size(), opt.leaves, 0, out.nodes, order, opt.margin);
    return out;
}

// A box of half-sides h at c, halved along its longest side down to `leaves` cells; a node's
// sphere is its cell's circumscribed sphere.
inline void box_node(const Eigen::Vector3d& c, const Eigen::Vector3d& h, std::size_t leaves,
                     std::uint32_t n, std::vector<sphere_node>& nodes, double margin) {
    nodes[n].s = {c, round_up(h.norm(), margin)};
    if (leaves <= 1) return;
    Eigen::Index axis = 0;
    h.maxCoeff(&axis);
    Eigen::Vector3d hh = h, d = Eigen::Vector3d::Zero();
    hh(axis) *= 0.5;
    d(axis) = hh(axis);
    const auto ch = static_cast<std::uint32_t>(nodes.size());
    nodes[n].child = ch;
    nodes.resize(nodes.size() + 2);
    box_node(c - d, hh, leaves / 2, ch, nodes, margin);
    box_node(c + d, hh, leaves - leaves / 2, ch + 1, nodes, margin);
}

// A capsule (radius r, segment |z| <= half) or a cylinder (|z| <= half): a node holds the part
// over [z - h, z + h], in the sphere at (0, 0, z) of radius r + h (capsule) or hypot(r, h).
inline void axial_node(double r, double z, double h, bool capsule, std::size_t leaves,
                       std::uint32_t n, std::vector<sphere_node>& nodes, double margin) {
    nodes[n].s = {Eigen::Vector3d(0.0, 0.0, z),
                  round_up(capsule ? r + h : std::hypot(r, h), margin)};
    // Cutting further stops paying once the pieces are much shorter than the radius.
    if (leaves <= 1 || h < 0.125 * r) return;
    const auto ch = static_cast<std::uint32_t>(nodes.size());
    nodes[n].child = ch;
    nodes.resize(nodes.size() + 2);
    axial_node(r, z - 0.5 * h, 0.5 * h, capsule, leaves / 2, ch, nodes, margin);
    axial_node(r, z + 0.5 * h, 0.5 * h, capsule, leaves - leaves / 2, ch + 1, nodes, margin);
}

} // namespace cover_detail

// The covering spheres of a shape, in the shape's frame (the frame its pose places; a mesh's
// vertices are in it). Throws on a size that is negative or not finite, a mesh without triangles
// or with a NaN vertex, no leaves or a negative margin.
[[nodiscard]] inline sphere_cover cover(const primitive& p, const cover_options& opt = {}) {
    const std::string name = "collision shape '" + p.name + "'";
    if (opt.leaves == 0 || opt.primitive_leaves == 0)
        throw error(errc::invalid_parameter, name + ": covering sphere leaves must be >= 1");
    if (!(opt.margin >= 0.0) || !std::isfinite(opt.margin))
        throw error(errc::invalid_parameter, name + ": covering sphere margin must be >= 0");
    if (!p.size.allFinite()) throw error(errc::not_finite, name + " has a NaN or Inf size");
    if (p.size.minCoeff() < 0.0)
        throw error(errc::non_positive_radius, name + " has a negative size");
    sphere_cover out;
    out.nodes.resize(1);
    switch (p.kind) {
    case shape_kind::sphere:
        out.nodes[0].s = {Eigen::Vector3d::Zero(), cover_detail::round_up(p.size.x(), opt.margin)};
        return out;
    case shape_kind::box:
        cover_detail::box_node(Eigen::Vector3d::Zero(), 0.5 * p.size, opt.primitive_leaves, 0,
                               out.nodes, opt.margin);
        return out;
    case shape_kind::capsule:
    case shape_kind::cylinder:
        cover_detail::axial_node(p.size.x(), 0.0, 0.5 * p.size.y(), p.kind == shape_kind::capsule,
                                 opt.primitive_leaves, 0, out.nodes, opt.margin);
        return out;
    case shape_kind::mesh:
        if (!p.mesh || p.mesh->triangles.empty())
            throw error(errc::invalid_parameter, name + " has no triangles");
        for (const auto& v : p.mesh->vertices)
            if (!v.allFinite()) throw error(errc::not_finite, name + " has a NaN or Inf vertex");
        return cover_detail::mesh_cover(*p.mesh, opt);
    }
    throw error(errc::invalid_parameter, name + " has an unknown kind");
}

// cover(p) with the default options, computed once per mesh and shared while the mesh lives (a
// robot's checkers, copies and reloads of the same mesh object): keyed by the mesh's address,
// checked against a weak pointer so that a new mesh at a reused address is fitted anew. Other
// shapes are cheap and fitted each time. Thread-safe.
[[nodiscard]] inline std::shared_ptr<const sphere_cover> shared_cover(const primitive& p) {
    if (p.kind != shape_kind::mesh || !p.mesh)
        return std::make_shared<const sphere_cover>(cover(p));
    struct entry {
        std::weak_ptr<const triangle_mesh> mesh;
        std::shared_ptr<const sphere_cover> cover;
    };
    static std::mutex m;
    static std::map<const triangle_mesh*, entry> cache;
    {
        const std::lock_guard<std::mutex> lock(m);
        const auto it = cache.find(p.mesh.get());
        if (it != cache.end() && it->second.mesh.lock() == p.mesh) return it->second.cover;
    }
    auto c = std::make_shared<const sphere_cover>(cover(p));
    const std::lock_guard<std::mutex> lock(m);
    std::erase_if(cache, [](const auto& kv) { return kv.second.mesh.expired(); });
    cache[p.mesh.get()] = {p.mesh, c};
    return c;
}

// How tight a cover is: the leaves' summed volume against the shape's own (a mesh: its local
// bounding box's, an upper bound of its hull's), and the farthest a leaf reaches beyond the
// shape's local bounding box.
struct cover_fit {
    std::size_t leaves = 0, depth = 0;
    double shape_volume = 0.0, leaf_volume = 0.0;
    double overreach = 0.0;
};

[[nodiscard]] inline cover_fit fit_of(const primitive& p, const sphere_cover& c) {
    constexpr double pi = 3.14159265358979323846;
    cover_fit f;
    const double r = p.size.x(), len = p.size.y();
    Eigen::Vector3d hi = Eigen::Vector3d::Zero();
    switch (p.kind) {
    case shape_kind::box:
    case shape_kind::mesh:
        f.shape_volume = p.size.prod();
        hi = 0.5 * p.size;
        break;
    case shape_kind::capsule:
        f.shape_volume = pi * r * r * (len + 4.0 / 3.0 * r);
        hi = Eigen::Vector3d(r, r, 0.5 * len + r);
        break;
    case shape_kind::cylinder:
        f.shape_volume = pi * r * r * len;
        hi = Eigen::Vector3d(r, r, 0.5 * len);
        break;
    case shape_kind::sphere:
        f.shape_volume = 4.0 / 3.0 * pi * r * r * r;
        hi = Eigen::Vector3d::Constant(r);
        break;
    }
    const Eigen::Vector3d centre = p.kind == shape_kind::mesh ? p.offset : Eigen::Vector3d::Zero();
    const auto leaves = c.leaves();
    f.leaves = leaves.size();
    f.depth = c.depth();
    for (const auto& s : leaves) {
        f.leaf_volume += 4.0 / 3.0 * pi * s.radius * s.radius * s.radius;
        const Eigen::Vector3d out =
            ((s.centre - centre).cwiseAbs().array() + s.radius) - hi.array();
        f.overreach = std::max(f.overreach, out.maxCoeff());
    }
    return f;
}

// ---------------------------------------------------------------------------------------------
// Placed covers and the sphere tier of a pair test

// A shape's cover placed in the world, lazily: a node's sphere when a traversal first reaches it
// at a pose; moved() says the pose changed. Spheres are (x, y, z, radius). No allocation after
// construction.
class placed_cover {
public:
    placed_cover() = default;
    explicit placed_cover(std::shared_ptr<const sphere_cover> c)
        : c_(std::move(c)), world_(c_->nodes.size()), at_(c_->nodes.size(), 0) {}

    [[nodiscard]] explicit operator bool() const noexcept { return c_ != nullptr; }
    [[nodiscard]] const sphere_cover& cover() const noexcept { return *c_; }
    [[nodiscard]] const std::shared_ptr<const sphere_cover>& shared() const noexcept { return c_; }
    void moved() noexcept { ++epoch_; }

    // Node n's sphere at pose tf (placed at the first call since moved()).
    [[nodiscard]] const Eigen::Vector4d& node(const Eigen::Isometry3d& tf, std::uint32_t n) {
        if (at_[n] != epoch_) {
            const sphere& s = c_->nodes[n].s;
            const Eigen::Vector3d c = tf * s.centre;
            world_[n] = Eigen::Vector4d(c.x(), c.y(), c.z(), s.radius);
            at_[n] = epoch_;
        }
        return world_[n];
    }
    [[nodiscard]] std::uint32_t child(std::uint32_t n) const noexcept { return c_->nodes[n].child; }

private:
    std::shared_ptr<const sphere_cover> c_;
    std::vector<Eigen::Vector4d> world_;
    std::vector<std::uint64_t> at_;
    std::uint64_t epoch_ = 1;
};

namespace cover_detail {

// Whether sphere s (world) certainly misses the solid by more than `gap`: its centre farther from
// the solid than its radius plus gap (the exact point distances of narrow_phase.hpp).
[[nodiscard]] inline bool misses(const Eigen::Vector4d& s, const narrow::solid& b,
                                 double gap = 0.0) noexcept {
    const Eigen::Vector3d c = s.head<3>();
    const double r = s[3] + gap;
    const auto local = [&] {
        return Eigen::Vector3d(b.tf.linear().transpose() * (c - b.tf.translation()));
    };
    switch (b.kind) {
    case shape_kind::box:
        return narrow::point_box_distance2(local(), 0.5 * b.size) > r * r;
    case shape_kind::capsule: {
        const Eigen::Vector3d p = local();
        const double h = 0.5 * b.size.y();
        const Eigen::Vector3d q(0.0, 0.0, std::clamp(p.z(), -h, h));
        const double rr = r + b.size.x();
        return (p - q).squaredNorm() > rr * rr;
    }
    case shape_kind::cylinder:
        return narrow::point_cylinder_distance2(local(), b.size.x(), 0.5 * b.size.y()) > r * r;
    case shape_kind::sphere: {
        const double rr = r + b.size.x();
        return (c - b.tf.translation()).squaredNorm() > rr * rr;
    }
    case shape_kind::mesh:
        return false; // not a solid: covers against covers
    }
    return false;
}

[[nodiscard]] inline bool misses(const Eigen::Vector4d& a, const Eigen::Vector4d& b,
                                 double gap = 0.0) noexcept {
    const double rr = a[3] + b[3] + gap;
    return (a.head<3>() - b.head<3>()).squaredNorm() > rr * rr;
}

// Traversal stacks: a tree of at most 2^31 nodes cut in halves is at most 64 deep in practice
// (a median cut halves the pieces); one pop pushes at most two entries.
inline constexpr std::size_t stack_size = 160;

} // namespace cover_detail

// The sphere tier of a pair test: true when the covering spheres prove shape A (its cover at pose
// ta) apart from the solid b (a box, capsule, cylinder or sphere): the tree is descended wherever
// a sphere touches b, and no leaf does. false: some leaf touches, the exact test decides. With a
// gap > 0: true proves the distance is more than gap (the spheres grown by it do not touch).
[[nodiscard]] inline bool spheres_apart(placed_cover& a, const Eigen::Isometry3d& ta,
                                        const narrow::solid& b, double gap = 0.0) {
    std::array<std::uint32_t, cover_detail::stack_size> stack;
    std::size_t top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const std::uint32_t n = stack[--top];
        if (cover_detail::misses(a.node(ta, n), b, gap)) continue;
        const std::uint32_t c = a.child(n);
        if (c == 0 || top + 2 > stack.size()) return false;
        stack[top++] = c + 1;
        stack[top++] = c;
    }
    return true;
}

// Two covers (meshes, or a mesh and any shape): true when no pair of leaves touches (or comes
// within gap), descending the larger sphere of each touching pair.
[[nodiscard]] inline bool spheres_apart(placed_cover& a, const Eigen::Isometry3d& ta,
                                        placed_cover& b, const Eigen::Isometry3d& tb,
                                        double gap = 0.0) {
    std::array<std::pair<std::uint32_t, std::uint32_t>, cover_detail::stack_size> stack;
    std::size_t top = 0;
    stack[top++] = {0, 0};
    while (top > 0) {
        const auto [i, j] = stack[--top];
        const Eigen::Vector4d& x = a.node(ta, i);
        const Eigen::Vector4d& y = b.node(tb, j);
        if (cover_detail::misses(x, y, gap)) continue;
        const std::uint32_t ci = a.child(i), cj = b.child(j);
        if ((ci == 0 && cj == 0) || top + 2 > stack.size()) return false;
        if (cj == 0 || (ci != 0 && x[3] >= y[3])) {
            stack[top++] = {ci + 1, j};
            stack[top++] = {ci, j};
        } else {
            stack[top++] = {i, cj + 1};
            stack[top++] = {i, cj};
        }
    }
    return true;
}

} // namespace pcaprm::geometry
