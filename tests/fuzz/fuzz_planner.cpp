// Fuzz target: pcaprm::region_prm with pca_sampling<D> and ball_regions<Q> (as
// examples/point_robot_slot.cpp) on small random problems: box_space<D>::unit_cube(), D = 2 or 3,
// a checker made of up to 6 discs / spheres, random start and goal, a small budget
// (max_samples <= 100) and parameters from the bytes, some of them invalid on purpose.
//
// Invariants:
//  * bad parameters, a start / goal of NaN or outside the bounds throw pcaprm::error (and nothing
//    else does; a valid run may only throw the motion-check cap, max_checks_per_motion, or refuse
//    a radius or width above 1e150 when it builds a ball or a box);
//  * a colliding start / goal is a status (invalid_start / invalid_goal), exactly when it collides;
//  * solved <=> a path; path.front() == start and path.back() == goal exactly; every waypoint in
//    the bounds and valid; every segment valid under what the planner checked: the segment at
//    `resolution` (with the chosen subdivision) and, if verify_factor > 1, at
//    resolution / verify_factor (subdivision `resolution`). An edge may have been checked from
//    either end, so each check must pass in one of the two directions;
//  * counters: nodes = free_samples + 2, free_samples <= samples, attempts <= samples,
//    the budget bounds the counted samples / attempts (and is reached if the budget is exhausted),
//    collision_checks = samples + motion_config_checks + 2 (1 or 2 for an invalid start / goal),
//    edges <= motion_checks, a forest (edges <= nodes - 1) unless connect_same_component,
//    rejected_edges <= motion_checks, 1 <= pca_set_size <= free_samples + 1, path.size() <= nodes;
//  * the same seed gives the same result (solve twice with the same planner object).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <pcaprm/planner/goal_sampling.hpp>
#include <pcaprm/planner/parameters.hpp>
#include <pcaprm/planner/region_family.hpp>
#include <pcaprm/planner/region_prm.hpp>
#include <pcaprm/planner/result.hpp>
#include <pcaprm/space/box_space.hpp>
#include <pcaprm/validity/motion_validator.hpp>

#include "fuzz_input.hpp"

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

template <int D>
struct discs {
    using Q = Eigen::Matrix<double, D, 1>;
    std::vector<Q> centres;
    std::vector<double> radii;
    [[nodiscard]] bool is_valid(const Q& q) const {
        for (std::size_t i = 0; i < centres.size(); ++i)
            if ((q - centres[i]).squaredNorm() <= radii[i] * radii[i]) return false;
        return true;
    }
};

// Parameter decoding: each value is mostly in its domain, sometimes out of it on purpose; `bad`
// collects the reasons the planner must refuse the setup.
struct setup {
    std::string bad;         // region_prm_parameters::validate() (or the roadmap) must throw
    std::string bad_sampler; // pca_sampling's sampler (built in solve) must throw
    std::string huge;        // finite values above 1e150: a pcaprm::error is allowed, not required
                             // (balls and boxes refuse extents above 1e150 when they are built)
    void refuse(bool cond, const char* why, std::string& into) {
        if (cond) into += std::string(why) + "; ";
    }
    void maybe(double x, const char* why) { refuse(std::isfinite(x) && x > 1e150, why, huge); }
};

double positive(fuzz::input& in, double lo, double hi) {
    // 1 in 16: 0, negative, NaN, +-inf or huge (1e200); else in [lo, hi].
    if (!in.chance(16)) return in.real(lo, hi);
    switch (in.byte() % 6) {
    case 5:
        return 1e200;
    case 0:
        return 0.0;
    case 1:
        return -in.real(lo, hi);
    case 2:
        return nan;
    case 3:
        return inf;
    default:
        return -inf;
    }
}

double probability(fuzz::input& in) {
    if (!in.chance(16)) return in.byte() % 5 == 0 ? static_cast<double>(in.byte() % 2) : in.unit();
    switch (in.byte() % 4) {
    case 0:
        return -0.25;
    case 1:
        return 1.5;
    case 2:
        return nan;
    default:
        return inf;
    }
}

pcaprm::region_prm_parameters make_parameters(fuzz::input& in, setup& s) {
    using pcaprm::region_prm_parameters;
    region_prm_parameters p;
    p.delta_r = positive(in, 0.02, 0.6);
    s.refuse(!(p.delta_r > 0.0) || !std::isfinite(p.delta_r), "delta_r", s.bad);
    s.maybe(p.delta_r, "delta_r");
    p.delta_i = positive(in, 0.01, 0.3);
    s.refuse(!(p.delta_i > 0.0) || !std::isfinite(p.delta_i), "delta_i", s.bad);
    s.maybe(p.delta_i, "delta_i");
    p.delta_g = in.flag() ? 0.0 : positive(in, 0.01, 0.5); // 0: delta_r
    s.refuse(!(p.delta_g >= 0.0) || !std::isfinite(p.delta_g), "delta_g", s.bad);
    s.maybe(p.delta_g, "delta_g");
    // k_VS, k_MS: 0..12; sometimes negative, both 0, or a wrapped negative.
    auto count = [&](int lo, int hi) {
        if (!in.chance(12)) return in.in_range(lo, hi);
        return in.flag() ? -1 - in.in_range(0, 3) : std::numeric_limits<int>::max();
    };
    p.k_vs = count(0, 12);
    p.k_ms = count(0, 4);
    s.refuse(p.k_vs < 0 || p.k_ms < 0 || (p.k_vs == 0 && p.k_ms == 0) || p.k_vs > 100000 ||
                 p.k_ms > 100000,
             "k_vs / k_ms", s.bad);
    p.count_free_vs = in.chance(48);
    p.count_free_ms = in.chance(48);
    p.draws_per_free = in.chance(12) ? (in.flag() ? 0 : std::numeric_limits<std::size_t>::max())
                                     : in.in_range<std::size_t>(1, 20);
    s.refuse((p.count_free_vs || p.count_free_ms) && p.draws_per_free == 0, "draws_per_free 0",
             s.bad);
    s.refuse(p.draws_per_free > 100'000'000, "draws_per_free (a wrapped -1)", s.bad);
    p.interpolated_samples = count(0, 4);
    s.refuse(p.interpolated_samples < 0 || p.interpolated_samples > 100000, "interpolated_samples",
             s.bad);
    p.connect_query_probability = probability(in);
    s.refuse(!(p.connect_query_probability >= 0.0 && p.connect_query_probability <= 1.0),
             "connect_query_probability", s.bad);
    p.connect_query_sources = in.chance(12) ? 8u + in.byte() : in.byte() % 8u;
    s.refuse(p.connect_query_sources > 7, "connect_query_sources", s.bad);
    // At most 100, half the time at most 40: with the sanitizers and libFuzzer's comparison
    // tracing a sample costs ~50-100 us (nanoflann's rebuilds allocate), and each input solves
    // twice.
    p.max_samples = in.chance(8) ? 0
                    : in.flag()  ? in.in_range<std::size_t>(1, 40)
                                 : in.in_range<std::size_t>(1, 100);
    s.refuse(p.max_samples == 0, "max_samples 0", s.bad);
    p.goal_bias = probability(in);
    s.refuse(!(p.goal_bias >= 0.0 && p.goal_bias <= 1.0), "goal_bias", s.bad);
    p.restart =
        in.flag() ? pcaprm::delta_m_restart::query_distance : pcaprm::delta_m_restart::goal_region;
    // resolution: [0.01, 0.1], 1 in 16 out of its domain, 1 in 32 so fine that every motion
    // check exceeds the cap (a pcaprm::error during solve, allowed).
    p.resolution = in.chance(8) ? 1e-300 : positive(in, 0.01, 0.1);
    s.refuse(!(p.resolution > 0.0) || !std::isfinite(p.resolution), "resolution", s.bad);
    s.maybe(p.resolution, "resolution");
    p.subdivision = in.flag() ? pcaprm::motion_subdivision::resolution
                              : pcaprm::motion_subdivision::power_of_two;
    {
        constexpr std::uint64_t caps[] = {0, 1, 2, 8, 64, 1000};
        if (in.chance(32)) p.max_checks_per_motion = caps[in.byte() % 6];
        s.refuse(p.max_checks_per_motion == 0, "max_checks_per_motion 0", s.bad);
    }
    p.budget = in.flag() ? pcaprm::sample_counting::checks : pcaprm::sample_counting::attempts;
    // verify_factor: 1 (no re-check) or (1, 10]; sometimes < 1, NaN or inf.
    if (in.chance(16)) {
        constexpr double vf[] = {0.5, 0.0, -1.0, nan, inf};
        p.verify_factor = vf[in.byte() % 5];
    } else {
        p.verify_factor = in.byte() % 4 == 0 ? 1.0 : in.real(1.0, 10.0);
    }
    s.refuse(!(p.verify_factor >= 1.0) || !std::isfinite(p.verify_factor), "verify_factor", s.bad);
    p.roadmap.neighbors = in.chance(8) ? 0 : in.in_range<std::size_t>(1, 10);
    s.refuse(p.roadmap.neighbors == 0, "neighbors 0", s.bad);
    if (in.chance(64)) {
        p.roadmap.max_edge_length = in.chance(64) ? (in.flag() ? 0.0 : nan) : in.real(0.05, 1.5);
        s.refuse(!(p.roadmap.max_edge_length > 0.0), "max_edge_length", s.bad);
    }
    p.roadmap.connect_same_component = in.chance(32);
    p.max_dry_attempts = in.chance(8) ? 0 : in.in_range<std::size_t>(1, 200);
    s.refuse(p.max_dry_attempts == 0, "max_dry_attempts 0", s.bad);
    return p;
}

template <int D>
pcaprm::pca_sampling<D> make_strategy(fuzz::input& in, setup& s) {
    pcaprm::pca_box_options box;
    if (in.flag()) {
        box.half_width_sigmas = positive(in, 1.0, 4.0);
        box.min_half_width = positive(in, 1e-4, 0.05);
    }
    s.refuse(!(box.half_width_sigmas > 0.0) || !std::isfinite(box.half_width_sigmas),
             "half_width_sigmas", s.bad_sampler);
    s.refuse(!(box.min_half_width > 0.0) || !std::isfinite(box.min_half_width), "min_half_width",
             s.bad_sampler);
    s.maybe(box.half_width_sigmas, "half_width_sigmas");
    s.maybe(box.min_half_width, "min_half_width");
    // min_samples: 0 (= D) or D..D+5; 1..D-1 is too few for a PCA.
    const std::size_t min_samples = in.chance(16) ? in.in_range<std::size_t>(1, D - 1)
                                    : in.flag()   ? 0
                                                  : in.in_range<std::size_t>(D, D + 5);
    s.refuse(min_samples != 0 && min_samples < D, "min_samples < D", s.bad_sampler);
    // window: 0 (none) or 2..50; 1 is refused.
    const std::size_t window = in.chance(16) ? 1 : in.flag() ? 0 : in.in_range<std::size_t>(2, 50);
    s.refuse(window == 1, "window 1", s.bad_sampler);
    return pcaprm::pca_sampling<D>(box, min_samples, window);
}

template <int D>
Eigen::Matrix<double, D, 1> make_query(fuzz::input& in, std::string& bad, const char* what) {
    Eigen::Matrix<double, D, 1> q;
    const std::uint8_t kind = in.byte();
    for (int j = 0; j < D; ++j) {
        if (kind < 16) // a corner or a face of the cube
            q[j] = static_cast<double>(in.byte() % 3) / 2.0;
        else if (kind < 24) // maybe out of bounds or NaN
            q[j] = in.number(-0.1, 1.1);
        else
            q[j] = in.unit();
    }
    if (!q.allFinite())
        bad += std::string(what) + " not finite; ";
    else if ((q.array() < 0.0).any() || (q.array() > 1.0).any())
        bad += std::string(what) + " out of bounds; ";
    return q;
}

template <class R>
bool same_result(const R& a, const R& b) {
    return a.status == b.status && a.path == b.path && a.samples == b.samples &&
           a.attempts == b.attempts && a.free_samples == b.free_samples && a.nodes == b.nodes &&
           a.edges == b.edges && a.motion_checks == b.motion_checks &&
           a.motion_config_checks == b.motion_config_checks &&
           a.collision_checks == b.collision_checks && a.pca_set_size == b.pca_set_size &&
           a.rejected_edges == b.rejected_edges && a.message == b.message;
}

template <int D>
void run(fuzz::input& in) {
    using Q = Eigen::Matrix<double, D, 1>;
    const auto space = pcaprm::box_space<D>::unit_cube();
    discs<D> world;
    const int n_obstacles = in.in_range(0, 6);
    for (int i = 0; i < n_obstacles; ++i) {
        Q c;
        for (int j = 0; j < D; ++j)
            c[j] = in.unit();
        world.centres.push_back(c);
        world.radii.push_back(0.4 * in.unit());
    }
    setup s;
    const auto params = make_parameters(in, s);
    auto strategy = make_strategy<D>(in, s);
    std::string bad_query;
    const Q start = make_query<D>(in, bad_query, "start");
    const Q goal = in.chance(8) ? start : make_query<D>(in, bad_query, "goal");
    const std::uint64_t seed = in.seed();

    fuzz::note("D ", D, " obstacles ", n_obstacles);
    for (std::size_t i = 0; i < world.centres.size(); ++i)
        fuzz::note("  disc (", world.centres[i].transpose(), ") r ", world.radii[i]);
    fuzz::note("start (", start.transpose(), ") goal (", goal.transpose(), ") seed ", seed);
    fuzz::note("delta_r ", params.delta_r, " delta_i ", params.delta_i, " delta_g ", params.delta_g,
               " k_vs ", params.k_vs, " k_ms ", params.k_ms, " count_free ", params.count_free_vs,
               params.count_free_ms, " draws_per_free ", params.draws_per_free, " interp ",
               params.interpolated_samples, " p_connect ", params.connect_query_probability,
               " sources ", params.connect_query_sources, " max_samples ", params.max_samples,
               " goal_bias ", params.goal_bias, " restart ", static_cast<int>(params.restart),
               " resolution ", params.resolution, " subdivision ",
               static_cast<int>(params.subdivision), " max_checks ", params.max_checks_per_motion,
               " budget ", static_cast<int>(params.budget), " verify_factor ", params.verify_factor,
               " k ", params.roadmap.neighbors, " max_edge ", params.roadmap.max_edge_length,
               " same_component ", params.roadmap.connect_same_component, " max_dry ",
               params.max_dry_attempts);
    fuzz::note("must refuse: [", s.bad, "] sampler: [", s.bad_sampler, "] query: [", bad_query,
               "] may refuse: [", s.huge, "]");

    using planner_t = pcaprm::region_prm<pcaprm::box_space<D>, discs<D>, pcaprm::ball_regions<Q>,
                                         pcaprm::pca_sampling<D>>;
    std::optional<planner_t> planner;
    const auto ctor_err = fuzz::catch_error(
        [&] { planner.emplace(space, world, pcaprm::ball_regions<Q>{}, strategy, params); });
    std::optional<pcaprm::plan_result<Q>> r1, r2;
    std::optional<fuzz::caught> err1, err2;
    if (!ctor_err) {
        err1 = fuzz::catch_error([&] {
            std::mt19937_64 rng(seed);
            r1.emplace(planner->solve(start, goal, rng));
        });
        err2 = fuzz::catch_error([&] {
            std::mt19937_64 rng(seed);
            r2.emplace(planner->solve(start, goal, rng));
        });
    }
    const auto& err = ctor_err ? ctor_err : err1;
    if (err) fuzz::note("threw: ", err->what);
    if (!ctor_err) {
        FUZZ_CHECK_MSG(err1.has_value() == err2.has_value() &&
                           (!err1 || (err1->code == err2->code && err1->what == err2->what)),
                       "planner_not_deterministic_error",
                       (err1 ? err1->what : "no error")
                           << " / " << (err2 ? err2->what : "no error"));
    }
    if (!s.bad.empty() || !bad_query.empty()) {
        FUZZ_CHECK_MSG(err.has_value(), "planner_accepts_bad_input", s.bad << bad_query);
        return;
    }
    const bool ends_valid = world.is_valid(start) && world.is_valid(goal);
    if (!s.bad_sampler.empty() && ends_valid) {
        FUZZ_CHECK_MSG(err.has_value(), "planner_accepts_bad_sampler", s.bad_sampler);
        return;
    }
    if (err) {
        // A valid setup may only hit the motion-check cap (resolution 1e-300, or a small cap),
        // or refuse a huge radius or width where a ball or box is built.
        FUZZ_CHECK_MSG(!s.huge.empty() ||
                           (!ctor_err && err->code == pcaprm::errc::invalid_parameter &&
                            err->what.find("max_checks_per_motion") != std::string::npos),
                       "planner_spurious_error", err->what);
        return;
    }
    const auto& r = *r1;
    FUZZ_CHECK_MSG(same_result(r, *r2), "planner_not_deterministic",
                   "status " << pcaprm::to_string(r.status) << " / "
                             << pcaprm::to_string(r2->status) << ", samples " << r.samples << " / "
                             << r2->samples << ", path " << r.path.size() << " / "
                             << r2->path.size());
    fuzz::note("status ", pcaprm::to_string(r.status), " samples ", r.samples, " attempts ",
               r.attempts, " free ", r.free_samples, " nodes ", r.nodes, " edges ", r.edges,
               " motions ", r.motion_checks, " motion configs ", r.motion_config_checks,
               " collision checks ", r.collision_checks, " |S| ", r.pca_set_size, " rejected ",
               r.rejected_edges, " path ", r.path.size(), " message ", r.message);

    // Start / goal in collision: a status, exactly then.
    if (!world.is_valid(start)) {
        FUZZ_CHECK(r.status == pcaprm::plan_status::invalid_start, "invalid_start_status");
        FUZZ_CHECK(r.collision_checks == 1 && r.samples == 0 && r.path.empty() && r.nodes == 0,
                   "invalid_start_counters");
        return;
    }
    if (!world.is_valid(goal)) {
        FUZZ_CHECK(r.status == pcaprm::plan_status::invalid_goal, "invalid_goal_status");
        FUZZ_CHECK(r.collision_checks == 2 && r.samples == 0 && r.path.empty() && r.nodes == 0,
                   "invalid_goal_counters");
        return;
    }
    FUZZ_CHECK(r.status != pcaprm::plan_status::invalid_start &&
                   r.status != pcaprm::plan_status::invalid_goal,
               "valid_ends_reported_invalid");

    // Counters.
    FUZZ_CHECK(r.nodes == r.free_samples + 2, "counter_nodes");
    FUZZ_CHECK(r.free_samples <= r.samples, "counter_free_samples");
    FUZZ_CHECK(r.attempts <= r.samples, "counter_attempts");
    const std::size_t used =
        params.budget == pcaprm::sample_counting::checks ? r.samples : r.attempts;
    FUZZ_CHECK(used <= params.max_samples, "counter_budget_overrun");
    if (r.status == pcaprm::plan_status::budget_exhausted) {
        FUZZ_CHECK(used >= params.max_samples, "counter_budget_not_reached");
    }
    FUZZ_CHECK(r.collision_checks == r.samples + r.motion_config_checks + 2,
               "counter_collision_checks");
    FUZZ_CHECK(r.edges <= r.motion_checks, "counter_edges_vs_motions");
    FUZZ_CHECK(r.rejected_edges <= r.motion_checks, "counter_rejected_edges");
    if (!params.roadmap.connect_same_component) {
        FUZZ_CHECK(r.edges + 1 <= r.nodes, "roadmap_not_a_forest");
    }
    FUZZ_CHECK(r.pca_set_size >= 1 && r.pca_set_size <= r.free_samples + 1, "counter_pca_set");
    FUZZ_CHECK(r.solved() == !r.path.empty(), "solved_iff_path");
    FUZZ_CHECK(r.solved() == r.message.empty(), "message_iff_failure");
    if (!r.solved()) return;

    // The path.
    FUZZ_CHECK(r.path.size() >= 2 && r.path.size() <= r.nodes, "path_size");
    FUZZ_CHECK(r.path.front() == start, "path_front_is_start");
    FUZZ_CHECK(r.path.back() == goal, "path_back_is_goal");
    for (const auto& q : r.path) {
        FUZZ_CHECK_MSG(q.allFinite() && pcaprm::in_bounds(space, q), "path_waypoint_out_of_bounds",
                       q.transpose());
        FUZZ_CHECK_MSG(world.is_valid(q), "path_waypoint_in_collision", q.transpose());
    }
    // What the planner checked: every edge at (resolution, subdivision) when it was added, and
    // every path edge at resolution / verify_factor before the path was returned; in either
    // direction (an edge is checked from its older end, and may be walked the other way).
    discs<D> checker = world;
    pcaprm::discrete_motion_validator coarse(space, checker, params.resolution, params.subdivision,
                                             pcaprm::space_distance{},
                                             params.max_checks_per_motion);
    std::optional<pcaprm::discrete_motion_validator<pcaprm::box_space<D>, discs<D>>> fine;
    if (params.verify_factor > 1.0)
        fine.emplace(space, checker, params.resolution / params.verify_factor,
                     pcaprm::motion_subdivision::resolution, pcaprm::space_distance{},
                     params.max_checks_per_motion);
    for (std::size_t i = 1; i < r.path.size(); ++i) {
        const Q& a = r.path[i - 1];
        const Q& b = r.path[i];
        FUZZ_CHECK_MSG(
            coarse.is_valid(a, b) || coarse.is_valid(b, a), "path_segment_invalid_at_resolution",
            "segment " << i << ": (" << a.transpose() << ") - (" << b.transpose() << ")");
        if (fine) {
            FUZZ_CHECK_MSG(fine->is_valid(a, b) || fine->is_valid(b, a),
                           "path_segment_invalid_at_verify_resolution",
                           "segment " << i << ": (" << a.transpose() << ") - (" << b.transpose()
                                      << ")");
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run(data, size, [](fuzz::input& in) {
        if (in.byte() % 2 == 0)
            run<2>(in);
        else
            run<3>(in);
    });
}
