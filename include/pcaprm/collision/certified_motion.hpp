#pragma once
// Certified motions: a proof that the straight motion between two configurations is free, from
// clearance lower bounds and displacement bounds (Schwarzer, Saha, Latombe, "Exact collision
// checking of robot paths", 2002/2005), instead of checking samples along it.
//
//   motion_certifier cert(make_robot_checker(robot, scene));   // any robot with a kinematic tree
//   auto c = cert.certify(q0, q1);          // certified, collision (t, bodies) or undecided (why)
//   auto p = certify_path(space, cert, path);                  // every waypoint and segment
//
// For every checked pair (a robot body and an obstacle, or a self pair) and an interval [t0, t1]
// of the motion q(t) = q0 + t (q1 - q0):
//   * mu = row . |q1 - q0| (t1 - t0) bounds how far any point of one body moves relative to the
//     other (robots/motion_bound.hpp: the displacement bound);
//   * d(t0), d(t1) are lower bounds of the pair's distance at the ends (clearance.hpp);
//   * at any t in between the distance is at least max(d(t0) - mu s, d(t1) - mu (1 - s)) with s
//     the fraction of the interval, so mu < d(t0) + d(t1) proves the pair free on all of it.
// An interval with a pair that is not proved free is cut in two at its middle, and only the pairs
// not yet proved are bounded there (the adaptive bisection). It ends with
//   * certified: every pair proved free on every interval;
//   * collision: a configuration where FCL's exact test finds a pair touching (with the pair);
//   * undecided: an interval shorter than min_step (in the configuration's Euclidean norm) still
//     has a pair that is not proved free (e.g. two bodies in grazing contact), or the query
//     budget is spent, or a coordinate is NaN or infinite: never called free.
//
// The clearance of a pair is bounded in tiers, each a lower bound, stopping at the first that
// answers the interval's question ("is it at least what the two halves need?"):
//   1. the gap between the two bodies' world AABBs;
//   2. the bodies' containing capsules (fcl_checker's filter: exact for capsules, containing for
//      boxes, cylinders and meshes), against the exact box when the other body is a box;
//   3. GJK's dual bound on the exact shapes (a mesh: the hull of its vertices);
//   4. only when 3 finds no gap: FCL's collide (a collision ends the check) and then FCL's distance
//      less distance_margin (a mesh's exact distance where its hull touches).
// No allocation per call once the buffers have grown to the deepest interval seen.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "../error.hpp"
#include "../geometry/clearance.hpp"
#include "../geometry/narrow_phase.hpp"
#include "../planner/path_tools.hpp"
#include "../robots/motion_bound.hpp"
#include "fcl_checker.hpp"

namespace pcaprm::collision {

enum class motion_status : std::uint8_t { certified, collision, undecided };

[[nodiscard]] constexpr const char* to_string(motion_status s) noexcept {
    switch (s) {
    case motion_status::certified:
        return "certified";
    case motion_status::collision:
        return "collision";
    case motion_status::undecided:
        return "undecided";
    }
    return "unknown";
}

// The verdict on one motion.
struct motion_certificate {
    motion_status status = motion_status::certified;
    double t = 0.0;          // collision: where on the motion (0 = start, 1 = end)
    double free_until = 0.0; // not certified: [0, free_until] is certified free
    std::string_view body;   // collision, undecided: the robot body of the pair (may be empty)
    std::string_view other;  // the obstacle or the other robot body
    bool self = false;       // the pair is a self pair
    std::string_view reason; // undecided: why
    std::size_t queries = 0; // clearance bounds computed
    std::size_t configurations = 0; // configurations placed (forward kinematics)
    [[nodiscard]] bool certified() const noexcept { return status == motion_status::certified; }
};

struct certifier_options {
    // Intervals shorter than this (Euclidean norm of the configuration change) are not cut.
    double min_step = 1e-6;
    // Clearance bounds per motion before it is reported undecided.
    std::size_t max_queries = 2'000'000;
    // Subtracted from FCL's distance (its GJK stops within 1e-6 m; 10x that is the margin).
    double distance_margin = 1e-5;

    void validate() const {
        if (!(std::isfinite(min_step) && min_step > 0.0))
            throw error(errc::invalid_parameter,
                        "certified motion: min_step must be a finite number > 0");
        if (max_queries == 0)
            throw error(errc::invalid_parameter, "certified motion: max_queries must be >= 1");
        if (!(std::isfinite(distance_margin) && distance_margin >= 0.0))
            throw error(errc::invalid_parameter,
                        "certified motion: distance_margin must be a finite number >= 0");
    }
};

template <link_model Model>
class motion_certifier {
public:
    using configuration = typename Model::configuration;
    using checker_type = fcl_checker<Model>;

    // The robot must describe its kinematic tree (robots/motion_bound.hpp): a robot that cannot
    // bound its motions is checked by sampling (pcaprm::verify_path), and says so.
    explicit motion_certifier(checker_type checker,
                              certifier_options o = {}) requires robots::has_kinematic_tree<Model>
        : c_(std::move(checker)), o_(o) {
        o_.validate();
        const std::size_t dof = static_cast<std::size_t>(c_.model_.dof());
        bound_ = robots::displacement_bound(c_.model_.kinematic_tree(), dof, c_.robot_shapes_);
        dof_ = dof;
        const auto add = [&](std::uint32_t i, std::uint32_t j, bool self,
                             const std::vector<double>& row) {
            pairs_.push_back({i, j, self});
            rows_.insert(rows_.end(), row.begin(), row.end());
        };
        for (std::uint32_t i = 0; i < c_.robot_.size(); ++i)
            for (std::uint32_t k = 0; k < c_.scene_.size(); ++k)
                if (!c_.excluded(i, k)) add(i, k, false, bound_.row(i));
        for (const auto& pr : c_.self_)
            add(pr.i, pr.j, true, bound_.pair_row(pr.i, pr.j));
        mu_.assign(pairs_.size(), 0.0);
        end_d_.assign(pairs_.size(), std::numeric_limits<double>::quiet_NaN());
        end_exact_.assign(pairs_.size(), 0);
        // Per shape: its chain and ball, for the bounds at a configuration (see moves()).
        const auto& tree = bound_.tree();
        for (std::size_t i = 0; i < c_.robot_.size(); ++i) {
            chain_begin_.push_back(static_cast<std::uint32_t>(chain_.size()));
            for (const auto& e : bound_.chain(i))
                chain_.push_back({static_cast<std::uint32_t>(e.link), e.radius});
            const auto b = robots::displacement_bound::shape_ball(c_.robot_shapes_[i].shape);
            ball_centre_.push_back(b.c);
            ball_radius_.push_back(b.r);
        }
        chain_begin_.push_back(static_cast<std::uint32_t>(chain_.size()));
        cum_.assign(chain_.size() + c_.robot_.size(), 0.0);
        for (const auto& l : tree) {
            link_axis_.push_back(l.axis.normalized());
            link_motion_.push_back(l.motion);
        }
        tv_.assign(tree.size(), 0.0);
        for (auto& pr : pairs_)
            if (pr.self) {
                pr.ki = static_cast<std::uint32_t>(bound_.chain_below_common(pr.i, pr.j));
                pr.kj = static_cast<std::uint32_t>(bound_.chain_below_common(pr.j, pr.i));
            } else {
                pr.ki = chain_begin_[pr.i + 1] - chain_begin_[pr.i];
            }
        epoch_.assign(c_.robot_.size(), 0);
        creq_.num_max_contacts = 1;
        creq_.enable_contact = false;
    }

    // The straight motion a -> b (the space's interpolation a + t (b - a)).
    [[nodiscard]] motion_certificate certify(const configuration& a, const configuration& b) {
        motion_certificate out;
        ++motions_;
        queries_ = configurations_ = 0;
        cert_ = &out;
        run(a, b);
        out.queries = queries_;
        out.configurations = configurations_;
        total_queries_ += queries_;
        total_configurations_ += configurations_;
        if (!out.certified()) ++uncertified_;
        return out;
    }

    // motion_validator: true when certified.
    [[nodiscard]] bool is_valid(const configuration& a, const configuration& b) {
        return certify(a, b).certified();
    }

    // FCL's exact verdict on one configuration (the checker's is_valid with its narrow phase).
    [[nodiscard]] bool is_valid(const configuration& q) {
        ++current_; // the checker places its shapes anew
        return c_.is_valid(q);
    }

    [[nodiscard]] const robots::displacement_bound& displacement() const noexcept { return bound_; }
    [[nodiscard]] const certifier_options& options() const noexcept { return o_; }
    [[nodiscard]] std::size_t pair_count() const noexcept { return pairs_.size(); }
    [[nodiscard]] checker_type& checker() noexcept { return c_; }
    // Totals over every certify call.
    [[nodiscard]] std::size_t motions() const noexcept { return motions_; }
    [[nodiscard]] std::size_t queries() const noexcept { return total_queries_; }
    [[nodiscard]] std::size_t configurations() const noexcept { return total_configurations_; }
    [[nodiscard]] std::size_t fcl_distance_calls() const noexcept { return fcl_distances_; }
    [[nodiscard]] std::size_t uncertified() const noexcept { return uncertified_; }

    // Per pair: clearance bounds computed so far (after enable_pair_counts()); diagnostics.
    void enable_pair_counts() { pair_queries_.assign(pairs_.size(), 0); }
    [[nodiscard]] const std::vector<std::size_t>& pair_counts() const noexcept {
        return pair_queries_;
    }
    [[nodiscard]] std::string pair_name(std::size_t p) const {
        const auto& pr = pairs_[p];
        return c_.robot_name_[pr.i] + " / " +
               (pr.self ? c_.robot_name_[pr.j] : c_.scene_name_[pr.j]);
    }

    // The last certify's displacement bound of pair p (tests).
    [[nodiscard]] double pair_motion_bound(std::size_t p) const { return mu_[p]; }

private:
    struct pair {
        std::uint32_t i, j; // robot shape; obstacle (scene) or robot shape (self)
        bool self;
        // The chain links that move the pair: the first ki of shape i's (and kj of shape j's).
        std::uint32_t ki = 0, kj = 0;
    };
    struct chain_entry {
        std::uint32_t link;
        double radius; // configuration-independent R_j
    };
    struct entry {
        std::uint32_t pair;
        double d0, d1; // clearance bounds at the interval's ends
    };

    [[nodiscard]] const double* row_ptr(std::size_t p) const { return rows_.data() + p * dof_; }
    struct row_view {
        const double* d;
        std::size_t n;
        [[nodiscard]] std::size_t size() const noexcept { return n; }
        double operator[](std::size_t k) const noexcept { return d[k]; }
    };
    [[nodiscard]] row_view row(std::size_t p) const { return {row_ptr(p), dof_}; }

    // Forward kinematics at q for an interval part of fraction h; shapes are placed, and their
    // displacement bounds computed, when a pair needs them (ensure).
    void place(const configuration& q, double h) {
        ++configurations_;
        c_.model_.link_frames(q, c_.frames_);
        ++current_;
        h_ = h;
    }

    // Shape i placed at the last place() and cum_ filled: cum_[base + k] bounds how far the
    // shape moves, over any part of fraction h_ that has the placed configuration at one end,
    // relative to the frame of its chain's k-th link, i.e. by the first k links of its chain.
    // With rho_j the distance of the shape's ball from axis j at the placed configuration, a
    // point's distance from axis j stays within rho_j + (its motion relative to frame j), so
    //     R_j' = min(R_j, rho_j + cum_[base + k])    (Schwarzer et al.'s R_j, made local).
    void ensure(std::uint32_t i) {
        if (epoch_[i] == current_) return;
        epoch_[i] = current_;
        c_.place_shape(i);
        const Eigen::Vector3d wc = c_.frames_[c_.robot_link_[i]] * ball_centre_[i];
        const std::size_t base = chain_begin_[i] + i; // cum_ has chain length + 1 per shape
        double cum = 0.0;
        cum_[base] = 0.0;
        const std::size_t n = chain_begin_[i + 1] - chain_begin_[i];
        for (std::size_t k = 0; k < n; ++k) {
            const chain_entry& e = chain_[chain_begin_[i] + k];
            const double tv = tv_[e.link] * h_;
            if (tv > 0.0) {
                if (link_motion_[e.link] == robots::joint_motion::revolute) {
                    const auto& f = c_.frames_[e.link];
                    const Eigen::Vector3d a = f.linear() * link_axis_[e.link];
                    const Eigen::Vector3d d = wc - f.translation();
                    const double rho = (d - d.dot(a) * a).norm() + ball_radius_[i];
                    cum += std::min(e.radius, rho + cum) * tv;
                } else {
                    cum += tv;
                }
            }
            cum_[base + k + 1] = cum;
        }
    }

    // Pair p's displacement bound over a part of fraction h_ next to the placed configuration.
    [[nodiscard]] double moves(std::uint32_t p) {
        const auto& pr = pairs_[p];
        ensure(pr.i);
        double m = cum_[chain_begin_[pr.i] + pr.i + pr.ki];
        if (pr.self) {
            ensure(pr.j);
            m += cum_[chain_begin_[pr.j] + pr.j + pr.kj];
        }
        return m * (1.0 + 1e-9) + 1e-15;
    }

    void collided(double t, std::uint32_t p) {
        auto& out = *cert_;
        out.status = motion_status::collision;
        out.t = t;
        name(out, p);
    }

    void name(motion_certificate& out, std::uint32_t p) const {
        const auto& pr = pairs_[p];
        out.body = c_.robot_name_[pr.i];
        out.other = pr.self ? std::string_view(c_.robot_name_[pr.j])
                            : std::string_view(c_.scene_name_[pr.j]);
        out.self = pr.self;
    }

    void run(const configuration& a, const configuration& b) {
        auto& out = *cert_;
        if (!a.allFinite() || !b.allFinite()) {
            out.status = motion_status::undecided;
            out.reason = "a coordinate of the motion is NaN or infinite";
            return;
        }
        a_ = a;
        dq_ = b - a;
        length_ = dq_.norm();
        const auto& tree = bound_.tree();
        for (std::size_t l = 0; l < tree.size(); ++l) {
            double v = 0.0;
            for (const auto& jr : tree[l].rates)
                v += jr.rate * std::abs(dq_[static_cast<Eigen::Index>(jr.coordinate)]);
            tv_[l] = v;
        }
        // Both ends, every pair, the start first: a pair far enough at one end is proved there.
        buf_.resize(std::max(buf_.size(), 4 * pairs_.size() + 64));
        // A path's segments share their ends: the bounds computed at the last motion's end are
        // reused at this one's start when it starts there (a lower bound is one, whatever it was
        // computed for; one that stopped early at its question is reused only if it answers
        // this one).
        const bool reuse = end_valid_ && (a.array() == end_q_.array()).all();
        end_valid_ = false;
        place(a, 1.0);
        std::size_t n = 0;
        for (std::uint32_t p = 0; p < pairs_.size(); ++p) {
            // The bound with the radii at a, and the configuration-independent one.
            mu_[p] = std::min(moves(p), robots::displacement_bound::bound(row(p), dq_));
            double d0;
            if (reuse && !std::isnan(end_d_[p]) && (end_exact_[p] || end_d_[p] > mu_[p]))
                d0 = end_d_[p];
            else
                d0 = bound_pair(p, mu_[p]);
            if (d0 < 0.0) return collided(0.0, p);
            if (d0 > mu_[p]) continue;
            buf_[n++] = {p, d0, 0.0};
        }
        std::fill(end_d_.begin(), end_d_.end(), std::numeric_limits<double>::quiet_NaN());
        end_q_ = b;
        if (n == 0) {
            end_valid_ = true;
            return;
        }
        place(b, 1.0);
        std::size_t m = 0;
        for (std::size_t k = 0; k < n; ++k) {
            auto e = buf_[k];
            const double mu = std::min(mu_[e.pair], moves(e.pair)); // also with the radii at b
            const double d1 = bound_pair(e.pair, mu - e.d0);
            if (d1 < 0.0) return collided(1.0, e.pair);
            end_d_[e.pair] = d1;
            end_exact_[e.pair] = !stopped_early_;
            if (e.d0 + d1 > mu) continue;
            e.d1 = d1;
            buf_[m++] = e;
        }
        end_valid_ = true;
        if (m > 0) interval(0.0, 1.0, 0, m, m);
    }

    // Certifies [t0, t1] given its unproved pairs buf_[begin, end); buf_ from `top` on is free
    // for the halves' lists. Sets *cert_ on failure; returns false when the verdict is not
    // "certified".
    bool interval(double t0, double t1, std::size_t begin, std::size_t end, std::size_t top) {
        if (begin == end) return true;
        auto& out = *cert_;
        if (length_ * (t1 - t0) <= o_.min_step) {
            out.status = motion_status::undecided;
            out.reason = "a pair is not proved free on an interval shorter than min_step";
            out.t = t0;
            out.free_until = t0;
            name(out, buf_[begin].pair);
            return false;
        }
        if (queries_ >= o_.max_queries) {
            out.status = motion_status::undecided;
            out.reason = "the clearance query budget (max_queries) is spent";
            out.t = t0;
            out.free_until = t0;
            name(out, buf_[begin].pair);
            return false;
        }
        const double tm = 0.5 * (t0 + t1);
        const double h = 0.5 * (t1 - t0);
        mid_ = a_ + tm * dq_;
        place(mid_, h);
        const std::size_t n = end - begin;
        if (buf_.size() < top + 2 * n) buf_.resize(2 * (top + 2 * n));
        std::size_t left = top, right = top + n; // the halves' lists
        std::size_t nl = 0, nr = 0;
        for (std::size_t k = begin; k < end; ++k) {
            const entry e = buf_[k];
            // Each half has the midpoint at one end: one bound serves both.
            const double muh = std::min(moves(e.pair), mu_[e.pair] * h);
            const double need = muh - std::min(e.d0, e.d1);
            const double dm = bound_pair(e.pair, need);
            if (dm < 0.0) {
                collided(tm, e.pair);
                out.free_until = t0; // intervals are proved left to right
                return false;
            }
            if (e.d0 + dm <= muh) buf_[left + nl++] = {e.pair, e.d0, dm};
            if (dm + e.d1 <= muh) buf_[right + nr++] = {e.pair, dm, e.d1};
        }
        // The right list next to the left one, so the left half's children start after both.
        for (std::size_t k = 0; k < nr; ++k)
            buf_[left + nl + k] = buf_[right + k];
        right = left + nl;
        const std::size_t free = right + nr; // the left half's lists must not overwrite these
        if (!interval(t0, tm, left, left + nl, free)) return false;
        return interval(tm, t1, right, right + nr, free);
    }

    // A lower bound of pair p's distance at the placed configuration, tier by tier until one
    // reaches `need`; -1 when FCL finds the pair in contact.
    double bound_pair(std::uint32_t p, double need) {
        ++queries_;
        if (!pair_queries_.empty()) ++pair_queries_[p];
        const auto& pr = pairs_[p];
        ensure(pr.i);
        if (pr.self) ensure(pr.j);
        fcl_detail::placed& A = c_.robot_[pr.i];
        fcl_detail::placed& B = pr.self ? c_.robot_[pr.j] : c_.scene_[pr.j];
        stopped_early_ = true;
        double lb = fcl_detail::aabb_gap(A, B);
        if (lb > need) return lb;
        // Containing capsules; a box against the exact box.
        double cap;
        if (B.kind == geometry::shape_kind::box) {
            const Eigen::Matrix3d rt = B.tf.linear().transpose();
            cap = std::sqrt(geometry::narrow::segment_box_distance2(
                      rt * (A.p0 - B.tf.translation()), rt * (A.p1 - B.tf.translation()),
                      0.5 * B.size)) -
                  A.r;
        } else {
            cap =
                std::sqrt(geometry::narrow::segment_distance2(A.p0, A.p1, B.p0, B.p1)) - A.r - B.r;
        }
        cap -= 1e-12 * (1.0 + std::abs(cap)); // rounding
        lb = std::max(lb, cap);
        if (lb > need) return lb;
        // Within 2 % of the distance is enough: intervals are halved, and a sharper bound saves
        // fewer halvings than its iterations cost.
        const auto g =
            geometry::narrow::clearance_lower_bound(solid(A), solid(B), need, 1e-7, 48, 0.02);
        lb = std::max(lb, g.lower);
        stopped_early_ = lb > need;
        if (lb > 0.0) return lb;
        // No gap between the hulls. A pair with a mesh: its covering spheres grown by `need`,
        // then by a quarter and a sixteenth of it (covering_spheres.hpp); none touching proves
        // the distance above that gap, and spares FCL's two calls.
        const bool ma = A.kind == geometry::shape_kind::mesh,
                   mb = B.kind == geometry::shape_kind::mesh;
        if (c_.spheres_ && (ma || mb) && need > 0.0)
            for (const double gap : {need, 0.25 * need, 0.0625 * need}) {
                if (fcl_detail::spheres_apart(A, B, gap)) {
                    stopped_early_ = true; // a bound, not the distance
                    return std::nextafter(gap, std::numeric_limits<double>::infinity());
                }
            }
        stopped_early_ = false;
        // No gap found: FCL's exact verdict, then its distance.
        result_.clear();
        if (fcl::collide(A.geometry.get(), A.tf, B.geometry.get(), B.tf, creq_, result_) > 0)
            return -1.0;
        ++fcl_distances_;
        fcl::DistanceResultd dres;
        const double d = fcl::distance(A.geometry.get(), A.tf, B.geometry.get(), B.tf, dreq_, dres);
        return std::max(lb, d - o_.distance_margin - 1e-6 * std::abs(d));
    }

    [[nodiscard]] static geometry::narrow::convex solid(const fcl_detail::placed& s) noexcept {
        geometry::narrow::convex c;
        c.kind = s.kind;
        c.size = &s.size;
        c.tf = &s.tf;
        if (s.kind == geometry::shape_kind::mesh && s.points) {
            c.points = s.points->data();
            c.count = s.points->size();
        }
        return c;
    }

    checker_type c_;
    certifier_options o_;
    robots::displacement_bound bound_;
    std::size_t dof_ = 0;
    std::vector<pair> pairs_;
    std::vector<double> rows_; // pairs_.size() x dof_
    std::vector<double> mu_;
    std::vector<entry> buf_;
    std::vector<std::size_t> pair_queries_;
    // The bounds at the last motion's end (NaN: not computed), whether each is as sharp as it
    // gets (not stopped at its question), and that end.
    std::vector<double> end_d_;
    std::vector<char> end_exact_;
    configuration end_q_{};
    bool end_valid_ = false, stopped_early_ = false;
    // Per shape: its chain (chain_[chain_begin_[i] .. chain_begin_[i + 1])), its ball (link
    // frame), the cumulative bounds at the placed configuration, and when they were computed.
    std::vector<std::uint32_t> chain_begin_;
    std::vector<chain_entry> chain_;
    std::vector<Eigen::Vector3d> ball_centre_;
    std::vector<double> ball_radius_, cum_;
    std::vector<std::uint64_t> epoch_;
    std::uint64_t current_ = 0;
    double h_ = 1.0;
    // Per link: its joint's axis (link frame), motion, and total variation over the motion.
    std::vector<Eigen::Vector3d> link_axis_;
    std::vector<robots::joint_motion> link_motion_;
    std::vector<double> tv_;
    configuration a_{}, dq_{}, mid_{};
    double length_ = 0.0;
    motion_certificate* cert_ = nullptr;
    std::size_t queries_ = 0, configurations_ = 0;
    std::size_t motions_ = 0, total_queries_ = 0, total_configurations_ = 0, fcl_distances_ = 0,
                uncertified_ = 0;
    fcl::CollisionRequestd creq_;
    fcl::CollisionResultd result_;
    fcl::DistanceRequestd dreq_;
};

// ---------------------------------------------------------------------------------------------
// fcl_checker's certified motions

template <link_model Model>
motion_certificate fcl_checker<Model>::certify_motion(
    const configuration& a, const configuration& b) requires robots::has_kinematic_tree<Model> {
    if (!certifier_.p) certifier_.p = std::make_unique<motion_certifier<Model>>(*this);
    return certifier_.p->certify(a, b);
}

template <link_model Model>
bool fcl_checker<Model>::motion_certified(
    const configuration& a, const configuration& b) requires robots::has_kinematic_tree<Model> {
    return certify_motion(a, b).certified();
}

template <link_model Model>
std::pair<std::size_t, std::size_t> fcl_checker<Model>::certification_counts() const noexcept {
    if constexpr (robots::has_kinematic_tree<Model>)
        if (certifier_.p) return {certifier_.p->queries(), certifier_.p->configurations()};
    return {0, 0};
}

// ---------------------------------------------------------------------------------------------
// Paths

struct path_certificate {
    motion_status status = motion_status::certified;
    bool waypoint = false;   // the verdict is about waypoint `index` (else segment index)
    std::size_t index = 0;   // waypoint, or segment i (waypoints i, i + 1)
    double t = 0.0;          // within the segment
    std::string body, other; // the pair (collision, undecided)
    bool self = false;
    std::string reason; // undecided: why
    std::size_t queries = 0, configurations = 0, fcl_checks = 0;
    [[nodiscard]] bool certified() const noexcept { return status == motion_status::certified; }
};

// Every waypoint (FCL's exact check) and every segment certified, in order; stops at the first
// that is not.
template <link_model Model>
[[nodiscard]] path_certificate
certify_path(motion_certifier<Model>& cert,
             const std::vector<typename Model::configuration>& path) {
    path_certificate out;
    for (std::size_t i = 0; i < path.size(); ++i) {
        ++out.fcl_checks;
        if (!path[i].allFinite()) {
            out.status = motion_status::undecided;
            out.waypoint = true;
            out.index = i;
            out.reason = "a coordinate of the waypoint is NaN or infinite";
            return out;
        }
        if (!cert.is_valid(path[i])) {
            out.status = motion_status::collision;
            out.waypoint = true;
            out.index = i;
            return out;
        }
    }
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const auto c = cert.certify(path[i], path[i + 1]);
        out.queries += c.queries;
        out.configurations += c.configurations;
        if (!c.certified()) {
            out.status = c.status;
            out.index = i;
            out.t = c.t;
            out.body = std::string(c.body);
            out.other = std::string(c.other);
            out.self = c.self;
            out.reason = std::string(c.reason);
            return out;
        }
    }
    return out;
}

// A path certificate as planner/path_tools.hpp's path_verification (valid = certified; detail
// names the segment, where on it, the pair, and for undecided the reason).
[[nodiscard]] inline path_verification as_verification(const path_certificate& c) {
    path_verification v;
    v.valid = c.certified();
    v.certified = c.certified();
    v.checks = c.fcl_checks;
    v.queries = c.queries;
    v.configurations = c.configurations;
    v.first_invalid = c.index;
    v.invalid_waypoint = c.waypoint;
    if (!c.certified()) {
        char buf[96];
        if (c.waypoint)
            std::snprintf(buf, sizeof buf, "%s at waypoint %zu", to_string(c.status), c.index);
        else
            std::snprintf(buf, sizeof buf, "%s in segment %zu at t = %.6f", to_string(c.status),
                          c.index, c.t);
        v.detail = buf;
        if (!c.body.empty())
            v.detail += ": " + c.body + (c.self ? " with robot body " : " with ") + c.other;
        if (!c.reason.empty()) v.detail += " (" + c.reason + ")";
    }
    return v;
}

// The path checked the way `mode` says: certified (the certifier made from `checker` when its
// robot has a kinematic tree; else sampled at `resolution`, with the reason in detail) or sampled.
template <configuration_space Space, link_model Model>
[[nodiscard]] path_verification check_path(const Space& space, fcl_checker<Model> checker,
                                           const std::vector<typename Model::configuration>& path,
                                           path_check mode, double resolution) {
    if (mode == path_check::certified) {
        if constexpr (robots::has_kinematic_tree<Model>) {
            motion_certifier<Model> cert(std::move(checker));
            return as_verification(certify_path(cert, path));
        } else {
            auto v = pcaprm::verify_path(space, checker, path, resolution);
            v.detail = "not certified: the robot gives no displacement bound (sampled instead)";
            return v;
        }
    }
    return pcaprm::verify_path(space, checker, path, resolution);
}

} // namespace pcaprm::collision
