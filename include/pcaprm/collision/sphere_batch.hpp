#pragma once
// The lanes tier: covering spheres (covering_spheres.hpp) of K configurations at once, in SIMD
// over the configurations ("lanes"), before any per-configuration test.
//
// Per robot body it keeps its cover's tree in the body's link frame: a mesh's down to a depth
// (default 16: all of it), a primitive's root only (its exact test, the analytic narrow phase,
// costs less than descending spheres). For a batch of K link frames (robots/frame_lanes.hpp) it
// places a node in all lanes by one multiply-add per lane, when a traversal first reaches it, and
// tests every pair the checker tests:
//   * a body with an obstacle: the union box of the body's root spheres over the lanes against the
//     obstacle's world box (all lanes apart at once), then the tree against the obstacle's exact
//     solid (the point distances of narrow_phase.hpp: box, sphere, capsule, cylinder; a mesh
//     obstacle by its cover's bound sphere), descended wherever a sphere touches in some lane;
//   * a self pair: tree against tree, the same way.
// A pair is apart in a lane when no leaf touches in it: a proof (each level's spheres contain the
// body; radii carry the cover's rounding margin). A pair not proved apart is open in that lane
// and goes at once to the caller's exact test for that lane and that pair only
// (fcl_checker::valid_lanes: the analytic narrow phase, FCL); a collision takes the lane out of
// the rest of the batch. A lane with no open pair is free, final.
//
// No collision library here; no allocation after construction. tests/test_sphere_batch.cpp checks
// the verdicts against the scalar checker's.
#include "../error.hpp"
#include "../geometry/covering_spheres.hpp"
#include "../geometry/shapes.hpp"
#include "../robots/frame_lanes.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace pcaprm::collision {

// The lanes of a batch: 4 doubles, one AVX2 register (two SSE2 ones without -mavx2).
inline constexpr std::size_t batch_lanes = 4;

// A pair not proved apart in one lane: robot body a with obstacle b (self false) or self pair b
// (self true).
struct open_pair {
    std::uint32_t a = 0, b = 0;
    bool self = false;
};

// What the lanes tier knows of a robot in a scene: immutable, built once, shared by copies.
class sphere_batch_model {
public:
    struct body {
        std::size_t link = 0;
        Eigen::Isometry3d offset = Eigen::Isometry3d::Identity(); // link frame -> body frame
        std::shared_ptr<const geometry::sphere_cover> cover;
        std::vector<std::uint32_t> obstacles; // the obstacles tested against it
        bool mesh = true;                     // false: a primitive, tested by its root sphere only
    };
    struct obstacle {
        geometry::shape_kind kind = geometry::shape_kind::box;
        Eigen::Vector3d size = Eigen::Vector3d::Zero();
        Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
        std::shared_ptr<const geometry::sphere_cover>
            cover; // a mesh's (its bound is what is tested)
    };

    // depth: how deep the lanes descend each body's tree (1 .. 16; nodes at that depth are the
    // lanes' leaves). Throws invalid_parameter on a body without a cover, an obstacle index out
    // of range, a self pair out of range or a bad depth.
    sphere_batch_model(const std::vector<body>& bodies, const std::vector<obstacle>& obstacles,
                       const std::vector<std::pair<std::uint32_t, std::uint32_t>>& self_pairs,
                       std::size_t depth = 16)
        : self_(self_pairs) {
        if (depth < 1 || depth > 16)
            throw error(errc::invalid_parameter, "sphere batch: depth must be 1 .. 16");
        for (const auto& b : bodies) {
            if (!b.cover || b.cover->nodes.empty())
                throw error(errc::invalid_parameter, "sphere batch: a body without a cover");
            body_data d;
            d.link = b.link;
            d.begin = static_cast<std::uint32_t>(nodes_.size());
            // The tree down to `depth` (a primitive: its root only, its exact test is cheap),
            // children kept side by side (child, child + 1).
            nodes_.push_back({link_sphere(b.offset, b.cover->nodes[0].s), 0});
            if (b.mesh) copy(*b.cover, b.offset, 0, d.begin, depth);
            d.end = static_cast<std::uint32_t>(nodes_.size());
            for (const std::uint32_t k : b.obstacles)
                if (k >= obstacles.size())
                    throw error(errc::invalid_parameter, "sphere batch: obstacle out of range");
            d.obstacles = b.obstacles;
            pairs_ += d.obstacles.size();
            bodies_.push_back(std::move(d));
        }
        for (const auto& o : obstacles)
            obstacles_.push_back(make_obstacle(o));
        for (const auto& [a, b] : self_)
            if (a >= bodies_.size() || b >= bodies_.size())
                throw error(errc::invalid_parameter, "sphere batch: self pair out of range");
        pairs_ += self_.size();
    }

    [[nodiscard]] std::size_t body_count() const noexcept { return bodies_.size(); }
    [[nodiscard]] std::size_t node_count() const noexcept { return nodes_.size(); }
    // Pairs tested per lane (body-obstacle and self).
    [[nodiscard]] std::size_t pair_count() const noexcept { return pairs_; }

private:
    template <std::size_t K>
    friend class sphere_batch;

    struct node {
        Eigen::Vector4d s;       // centre in the link frame, radius
        std::uint32_t child = 0; // index into nodes_ of the first child (0: a leaf)
    };
    struct body_data {
        std::size_t link = 0;
        std::uint32_t begin = 0, end = 0; // its nodes, the root first
        std::vector<std::uint32_t> obstacles;
    };
    struct obstacle_data {
        geometry::shape_kind kind = geometry::shape_kind::box;
        Eigen::Vector3d h = Eigen::Vector3d::Zero();      // box: half sizes; z: half length
        Eigen::Matrix3d rt = Eigen::Matrix3d::Identity(); // world -> obstacle rotation
        Eigen::Vector3d t = Eigen::Vector3d::Zero();
        double radius = 0.0; // sphere, capsule, cylinder; a mesh: its bound's
        Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero(); // world box
    };

    [[nodiscard]] static Eigen::Vector4d link_sphere(const Eigen::Isometry3d& offset,
                                                     const geometry::sphere& s) {
        const Eigen::Vector3d c = offset * s.centre;
        return {c.x(), c.y(), c.z(), s.radius};
    }

    // Copies the children of cover node n (already copied at nodes_[at]) down to depth d.
    void copy(const geometry::sphere_cover& c, const Eigen::Isometry3d& offset, std::uint32_t n,
              std::uint32_t at, std::size_t d) {
        const std::uint32_t ch = c.nodes[n].child;
        if (d == 0 || ch == 0) return;
        const auto first = static_cast<std::uint32_t>(nodes_.size());
        nodes_[at].child = first;
        nodes_.push_back({link_sphere(offset, c.nodes[ch].s), 0});
        nodes_.push_back({link_sphere(offset, c.nodes[ch + 1].s), 0});
        copy(c, offset, ch, first, d - 1);
        copy(c, offset, ch + 1, first + 1, d - 1);
    }

    [[nodiscard]] static obstacle_data make_obstacle(const obstacle& o) {
        obstacle_data d;
        d.kind = o.kind;
        const Eigen::Matrix3d& R = o.tf.linear();
        d.rt = R.transpose();
        d.t = o.tf.translation();
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        switch (o.kind) {
        case geometry::shape_kind::box:
            d.h = 0.5 * o.size;
            e = R.cwiseAbs() * d.h;
            break;
        case geometry::shape_kind::sphere:
            d.radius = o.size.x();
            e.setConstant(d.radius);
            break;
        case geometry::shape_kind::capsule:
        case geometry::shape_kind::cylinder:
            d.radius = o.size.x();
            d.h = Eigen::Vector3d(0.0, 0.0, 0.5 * o.size.y());
            e = R.col(2).cwiseAbs() * d.h.z() + Eigen::Vector3d::Constant(d.radius);
            break;
        case geometry::shape_kind::mesh: {
            if (!o.cover || o.cover->nodes.empty())
                throw error(errc::invalid_parameter,
                            "sphere batch: a mesh obstacle without a cover");
            const geometry::sphere& s = o.cover->bound();
            d.t = o.tf * s.centre;
            d.radius = s.radius;
            e.setConstant(d.radius);
            break;
        }
        }
        // Rounded outward: the box is only a filter, but it must not lose a touching sphere.
        const Eigen::Vector3d pad = (e.cwiseAbs() + d.t.cwiseAbs()) * 1e-12;
        d.lo = d.t - e - pad;
        d.hi = d.t + e + pad;
        return d;
    }

    std::vector<body_data> bodies_;
    std::vector<node> nodes_;
    std::vector<obstacle_data> obstacles_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> self_;
    std::size_t pairs_ = 0;
};

// The scratch of one checker: the spheres of a batch, placed lazily, and each lane's open pairs.
template <std::size_t K>
class sphere_batch {
    static_assert(K >= 1 && K <= 32, "sphere_batch: 1 .. 32 lanes");

public:
    using lanes = robots::frame_lanes<K>;
    struct points {
        alignas(32) double x[K], y[K], z[K];
    };

    sphere_batch() = default;
    explicit sphere_batch(std::shared_ptr<const sphere_batch_model> m) : m_(std::move(m)) {
        placed_.resize(m_->nodes_.size());
        at_.assign(m_->nodes_.size(), 0);
    }

    [[nodiscard]] const sphere_batch_model& model() const noexcept { return *m_; }

    // Tests every pair in the lanes of `active` (bit l: lane l) at the link frames `frames`.
    // A pair the spheres leave open in lane l goes to exact(l, pair) at once (true: it collides);
    // a lane with a collision leaves the batch, and with `stop` set the first one ends it (the
    // other lanes then count as not free). The pair that collided last time goes first. Returns
    // the lanes proved free: no pair open, or every open pair found apart by exact().
    template <class Exact>
    [[nodiscard]] unsigned run(const std::vector<lanes>& frames, unsigned active, Exact&& exact,
                               bool stop = false) {
        ++epoch_;
        const auto& M = *m_;
        unsigned live = active;
        const auto settle = [&](unsigned open, const open_pair& p) {
            for (std::size_t l = 0; l < K && open != 0; ++l) {
                if (!(open >> l & 1u)) continue;
                open &= ~(1u << l);
                ++opened_;
                if (exact(l, p)) {
                    live &= ~(1u << l);
                    last_ = p;
                    has_last_ = true;
                    if (stop) return false;
                }
            }
            return true;
        };
        const auto body_obstacle = [&](std::uint32_t i, std::uint32_t k) {
            return descend(frames[M.bodies_[i].link], M.bodies_[i].begin, M.obstacles_[k], live);
        };
        const auto self_pair = [&](std::uint32_t s) {
            const auto [a, b] = M.self_[s];
            return descend(frames[M.bodies_[a].link], M.bodies_[a].begin, frames[M.bodies_[b].link],
                           M.bodies_[b].begin, live);
        };
        if (has_last_) {
            const unsigned o = last_.self ? self_pair(last_.b) : body_obstacle(last_.a, last_.b);
            if (!settle(o, last_)) return 0;
        }
        const open_pair memo = last_;
        const bool had = has_last_;
        const auto skip = [&](const open_pair& p) {
            return had && memo.self == p.self && memo.a == p.a && memo.b == p.b;
        };
        // Body with obstacle.
        for (std::uint32_t i = 0; i < M.bodies_.size() && live != 0; ++i) {
            const auto& b = M.bodies_[i];
            if (b.obstacles.empty()) continue;
            const points& p = at(frames[b.link], b.begin);
            const double r = M.nodes_[b.begin].s[3];
            Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
            Eigen::Vector3d hi = -lo;
            for (std::size_t l = 0; l < K; ++l) {
                if (!(live >> l & 1u)) continue;
                const Eigen::Vector3d c(p.x[l], p.y[l], p.z[l]);
                lo = lo.cwiseMin(c);
                hi = hi.cwiseMax(c);
            }
            // A NaN centre leaves lo/hi NaN or infinite: the comparisons below keep the pair.
            lo.array() -= r;
            hi.array() += r;
            for (const std::uint32_t k : b.obstacles) {
                const auto& o = M.obstacles_[k];
                if (lo.x() > o.hi.x() || lo.y() > o.hi.y() || lo.z() > o.hi.z() ||
                    o.lo.x() > hi.x() || o.lo.y() > hi.y() || o.lo.z() > hi.z())
                    continue;
                const open_pair pr{i, k, false};
                if (skip(pr)) continue;
                if (!settle(body_obstacle(i, k), pr)) return 0;
                if (live == 0) break;
            }
        }
        // Self pairs.
        for (std::uint32_t s = 0; s < M.self_.size() && live != 0; ++s) {
            const open_pair pr{M.self_[s].first, s, true};
            if (skip(pr)) continue;
            if (!settle(self_pair(s), pr)) return 0;
        }
        return live;
    }

    // Pairs the spheres left open, summed over lanes and batches (they went to exact()).
    [[nodiscard]] std::size_t opened() const noexcept { return opened_; }

private:
    using obstacle_data = sphere_batch_model::obstacle_data;
    // Trees of depth <= 16: a pair descends at most 32 times, one pending sibling each, so 33
    // entries suffice; a full stack would leave the lanes open (the exact test decides).
    static constexpr std::size_t stack_size = 96;

    // Node n placed in the K frames f (the first time this batch asks for it).
    [[nodiscard]] const points& at(const lanes& f, std::uint32_t n) {
        points& out = placed_[n];
        if (at_[n] != epoch_) {
            const Eigen::Vector4d& c = m_->nodes_[n].s;
            for (std::size_t l = 0; l < K; ++l) {
                out.x[l] = f.r[0][l] * c.x() + f.r[1][l] * c.y() + f.r[2][l] * c.z() + f.t[0][l];
                out.y[l] = f.r[3][l] * c.x() + f.r[4][l] * c.y() + f.r[5][l] * c.z() + f.t[1][l];
                out.z[l] = f.r[6][l] * c.x() + f.r[7][l] * c.y() + f.r[8][l] * c.z() + f.t[2][l];
            }
            at_[n] = epoch_;
        }
        return out;
    }

    // The lanes of `mask` whose leaves touch the obstacle: the tree descended in all lanes at
    // once wherever a sphere touches in some lane (the lanes it misses drop out below it).
    [[nodiscard]] unsigned descend(const lanes& f, std::uint32_t root, const obstacle_data& o,
                                   unsigned mask) {
        std::array<std::pair<std::uint32_t, unsigned>, stack_size> stack;
        std::size_t top = 0;
        stack[top++] = {root, mask};
        unsigned open = 0;
        while (top > 0) {
            const auto [n, m] = stack[--top];
            const unsigned t = touches(at(f, n), m_->nodes_[n].s[3], o) & m & ~open;
            if (t == 0) continue;
            const std::uint32_t c = m_->nodes_[n].child;
            if (c == 0 || top + 2 > stack.size()) { // a leaf (or a full stack: not apart)
                open |= t;
                if (open == mask) break;
                continue;
            }
            stack[top++] = {c + 1, t};
            stack[top++] = {c, t};
        }
        return open;
    }

    // Two bodies' trees against each other in all lanes at once (the larger sphere descended).
    [[nodiscard]] unsigned descend(const lanes& fa, std::uint32_t ra, const lanes& fb,
                                   std::uint32_t rb, unsigned mask) {
        struct entry {
            std::uint32_t a, b;
            unsigned m;
        };
        std::array<entry, stack_size> stack;
        std::size_t top = 0;
        stack[top++] = {ra, rb, mask};
        unsigned open = 0;
        const auto& N = m_->nodes_;
        while (top > 0) {
            const entry e = stack[--top];
            const double rr = N[e.a].s[3] + N[e.b].s[3];
            const unsigned t = meet(at(fa, e.a), at(fb, e.b), rr * rr) & e.m & ~open;
            if (t == 0) continue;
            const std::uint32_t ca = N[e.a].child, cb = N[e.b].child;
            if ((ca == 0 && cb == 0) || top + 2 > stack.size()) {
                open |= t;
                if (open == mask) break;
                continue;
            }
            if (cb == 0 || (ca != 0 && N[e.a].s[3] >= N[e.b].s[3])) {
                stack[top++] = {ca + 1, e.b, t};
                stack[top++] = {ca, e.b, t};
            } else {
                stack[top++] = {e.a, cb + 1, t};
                stack[top++] = {e.a, cb, t};
            }
        }
        return open;
    }

    // The lanes in which sphere (p[l], r) touches the obstacle (is not proved apart from it; NaN
    // compares false, so a NaN lane touches).
    [[nodiscard]] static unsigned touches(const points& p, double r,
                                          const obstacle_data& o) noexcept {
        alignas(32) double d2[K] = {}; // (0: touching, for a kind not listed below)
        double lim = r * r;
        switch (o.kind) {
        case geometry::shape_kind::sphere:
        case geometry::shape_kind::mesh: {
            const double rr = r + o.radius;
            lim = rr * rr;
            for (std::size_t l = 0; l < K; ++l) {
                const double dx = p.x[l] - o.t.x(), dy = p.y[l] - o.t.y(), dz = p.z[l] - o.t.z();
                d2[l] = dx * dx + dy * dy + dz * dz;
            }
            break;
        }
        case geometry::shape_kind::box:
        case geometry::shape_kind::capsule:
        case geometry::shape_kind::cylinder: {
            const Eigen::Matrix3d& R = o.rt;
            alignas(32) double lx[K], ly[K], lz[K];
            for (std::size_t l = 0; l < K; ++l) {
                const double dx = p.x[l] - o.t.x(), dy = p.y[l] - o.t.y(), dz = p.z[l] - o.t.z();
                lx[l] = R(0, 0) * dx + R(0, 1) * dy + R(0, 2) * dz;
                ly[l] = R(1, 0) * dx + R(1, 1) * dy + R(1, 2) * dz;
                lz[l] = R(2, 0) * dx + R(2, 1) * dy + R(2, 2) * dz;
            }
            if (o.kind == geometry::shape_kind::box) {
                for (std::size_t l = 0; l < K; ++l) {
                    const double ex = std::max(std::abs(lx[l]) - o.h.x(), 0.0);
                    const double ey = std::max(std::abs(ly[l]) - o.h.y(), 0.0);
                    const double ez = std::max(std::abs(lz[l]) - o.h.z(), 0.0);
                    d2[l] = ex * ex + ey * ey + ez * ez;
                }
            } else if (o.kind == geometry::shape_kind::capsule) {
                const double rr = r + o.radius;
                lim = rr * rr;
                for (std::size_t l = 0; l < K; ++l) {
                    const double ez = std::max(std::abs(lz[l]) - o.h.z(), 0.0);
                    d2[l] = lx[l] * lx[l] + ly[l] * ly[l] + ez * ez;
                }
            } else {
                for (std::size_t l = 0; l < K; ++l) {
                    const double rho = std::sqrt(lx[l] * lx[l] + ly[l] * ly[l]);
                    const double er = std::max(rho - o.radius, 0.0);
                    const double ez = std::max(std::abs(lz[l]) - o.h.z(), 0.0);
                    d2[l] = er * er + ez * ez;
                }
            }
            break;
        }
        }
        unsigned t = 0;
        for (std::size_t l = 0; l < K; ++l)
            t |= static_cast<unsigned>(!(d2[l] > lim)) << l;
        return t;
    }

    [[nodiscard]] static unsigned meet(const points& a, const points& b, double lim) noexcept {
        unsigned t = 0;
        for (std::size_t l = 0; l < K; ++l) {
            const double dx = a.x[l] - b.x[l], dy = a.y[l] - b.y[l], dz = a.z[l] - b.z[l];
            t |= static_cast<unsigned>(!(dx * dx + dy * dy + dz * dz > lim)) << l;
        }
        return t;
    }

    std::shared_ptr<const sphere_batch_model> m_;
    std::vector<points> placed_;
    std::vector<std::uint64_t> at_;
    std::uint64_t epoch_ = 0;
    open_pair last_{};
    bool has_last_ = false;
    std::size_t opened_ = 0;
};

} // namespace pcaprm::collision
