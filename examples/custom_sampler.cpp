// Your own problem, your own sampler, composed at compile time with the paper's PCA strategy.
//
// A planar 3-link arm (joint angles q in [-pi, pi]^3) reaches into a narrow slot between two
// blocks. The regions are balls around the *wrist* (the end of link 2, through a custom
// projection), lifted back to configurations by the arm's analytic 2-link IK; the V_S slot is
// filled by a mixture of the PCA strategy (70%) and a user strategy that jitters the goal.
//
//   custom_sampler [--runs N]      prints success and median samples: PCA, user, mixture
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <pcaprm/pcaprm.hpp>

namespace {

using Q = Eigen::Vector3d;
using P = Eigen::Vector2d;
constexpr double l1 = 1.0, l2 = 0.8, l3 = 0.4; // link lengths
constexpr double pi = std::numbers::pi;

// --- the arm: forward kinematics and its collision check ---------------------------------------
[[nodiscard]] P wrist(const Q& q) {
    return {l1 * std::cos(q[0]) + l2 * std::cos(q[0] + q[1]),
            l1 * std::sin(q[0]) + l2 * std::sin(q[0] + q[1])};
}
[[nodiscard]] P tip(const Q& q) {
    return wrist(q) + l3 * P(std::cos(q[0] + q[1] + q[2]), std::sin(q[0] + q[1] + q[2]));
}

struct box { // axis-aligned rectangle [lo, hi]
    P lo, hi;
};
// Does the segment a-b meet the rectangle? (Liang-Barsky clipping.)
[[nodiscard]] bool segment_hits(const box& r, const P& a, const P& b) {
    double t0 = 0.0, t1 = 1.0;
    const P d = b - a;
    for (int i = 0; i < 2; ++i) {
        if (std::abs(d[i]) < 1e-15) {
            if (a[i] < r.lo[i] || a[i] > r.hi[i]) return false;
            continue;
        }
        double ta = (r.lo[i] - a[i]) / d[i], tb = (r.hi[i] - a[i]) / d[i];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    }
    return true;
}

// A horizontal slot 0.06 high and 0.55 deep between two blocks, closed at the back; the tool
// (link 3) must enter it level with the slot. A third block hangs in the way from above.
struct arm_world {
    std::vector<box> obstacles{{{1.35, 0.78}, {1.9, 1.2}},
                               {{1.35, 0.30}, {1.9, 0.72}},
                               {{1.9, 0.30}, {2.0, 1.2}},
                               {{0.45, 1.45}, {0.85, 1.95}}};
    [[nodiscard]] bool is_valid(const Q& q) const {
        const P base(0.0, 0.0), elbow(l1 * std::cos(q[0]), l1 * std::sin(q[0]));
        const P w = wrist(q), t = tip(q);
        for (const auto& r : obstacles)
            if (segment_hits(r, base, elbow) || segment_hits(r, elbow, w) || segment_hits(r, w, t))
                return false;
        return true;
    }
};

// --- the projection and its lift (what a region needs besides the identity) -----------------
struct wrist_projection {
    [[nodiscard]] P operator()(const Q& q) const { return wrist(q); }
};
// Lift a wrist point back to a configuration: 2-link IK on the centre configuration's elbow
// branch, the last joint near the centre's. nullopt when the point is out of reach.
struct wrist_lift {
    double spread = 0.5; // last joint: centre's +- spread
    template <class Rng>
    [[nodiscard]] std::optional<Q> operator()(const P& x, const Q& centre, Rng& rng) const {
        const double c2 = (x.squaredNorm() - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
        if (c2 < -1.0 || c2 > 1.0) return std::nullopt;
        const double q2 = (centre[1] >= 0.0 ? 1.0 : -1.0) * std::acos(c2);
        const double q1 =
            std::atan2(x.y(), x.x()) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
        const double q3 = centre[2] + pcaprm::uniform(rng, -spread, spread);
        return Q(std::remainder(q1, 2.0 * pi), q2, q3);
    }
};

// --- a user-written strategy: jitter the goal configuration --------------------------------
struct goal_jitter {
    double sigma = 0.15; // rad
    template <class Ctx>
    void reset(Ctx&) {}
    template <class Ctx, pcaprm::random_engine Rng>
    [[nodiscard]] std::optional<typename Ctx::configuration> sample(Ctx& ctx, Rng& rng) {
        typename Ctx::configuration q = ctx.goal();
        for (Eigen::Index i = 0; i < q.size(); ++i)
            q[i] += sigma * pcaprm::standard_normal(rng);
        if (!pcaprm::in_bounds(ctx.space(), q) || !ctx.checker().is_valid(q)) return std::nullopt;
        return q;
    }
    template <class Ctx>
    void observe(Ctx&, const typename Ctx::configuration&, bool) {}
};

template <class Strategy>
void run(const char* name, Strategy strategy, int runs) {
    const pcaprm::box_space<3> space(Q::Constant(-pi), Q::Constant(pi));
    arm_world world;
    using regions = pcaprm::ball_regions<Q, wrist_projection, wrist_lift, wrist_lift>;
    pcaprm::region_prm_parameters params;
    params.delta_r = 0.3; // wrist metres
    params.delta_i = 0.1;
    params.resolution = 0.01; // rad
    params.max_samples = 20000;
    const Q start(pi / 2.0, 0.0, 0.0); // arm straight up
    // Goal: wrist at (1.2, 0.75), elbow up, tool horizontal: the tip at (1.6, 0.75), 0.25 deep
    // in the slot.
    std::mt19937_64 unused(0);
    Q goal = *wrist_lift{0.0}(P(1.2, 0.75), Q(0.0, 1.0, 0.0), unused);
    goal[2] = -(goal[0] + goal[1]);
    if (!world.is_valid(start) || !world.is_valid(goal)) {
        std::fprintf(stderr, "start or goal in collision\n");
        std::exit(1);
    }
    int solved = 0;
    std::vector<double> samples;
    for (int seed = 1; seed <= runs; ++seed) {
        pcaprm::region_prm planner(space, world, regions{}, strategy, params);
        std::mt19937_64 rng(static_cast<unsigned>(seed));
        const auto r = planner.solve(start, goal, rng);
        if (r.solved()) ++solved;
        samples.push_back(static_cast<double>(r.samples));
    }
    std::nth_element(samples.begin(), samples.begin() + samples.size() / 2, samples.end());
    std::printf("%-28s solved %2d/%d  median samples %6.0f\n", name, solved, runs,
                samples[samples.size() / 2]);
}

} // namespace

int main(int argc, char** argv) {
    int runs = 20;
    if (argc == 3 && std::strcmp(argv[1], "--runs") == 0) runs = std::max(1, std::atoi(argv[2]));
    std::printf("planar 3-link arm into a 0.06-wide slot, %d seeds, 20,000 samples\n", runs);
    run("pca_sampling", pcaprm::pca_sampling<3>{}, runs);
    run("goal_jitter (user)", goal_jitter{}, runs);
    run("mixture 70% pca + 30% user",
        pcaprm::mixture(pcaprm::pca_sampling<3>{}, goal_jitter{}, 0.7), runs);
}
