// Micro-benchmarks (Google Benchmark) of the pieces the planner spends its time in.
//
//   bench_micro --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// 11-D throughout (the TX90 + SAH control space). Random points are uniform in [0, 1]^11 from a
// fixed-seed std::mt19937_64, so every run measures the same inputs.
#include <benchmark/benchmark.h>

#include <pcaprm/apps/grasp.hpp>
#include <pcaprm/apps/task_files.hpp>
#include <pcaprm/apps/tx90_sah_checker.hpp>
#include <pcaprm/collision/robot_checker.hpp>
#include <pcaprm/neighbors/brute_force_index.hpp>
#include <pcaprm/neighbors/nanoflann_index.hpp>
#include <pcaprm/pca/incremental_covariance.hpp>
#include <pcaprm/pca/principal_components.hpp>
#include <pcaprm/region/pca_box.hpp>
#include <pcaprm/robots/tx90_sah/model.hpp>
#include <pcaprm/robots/tx90_sah/regions.hpp>
#include <pcaprm/robots/tx90_sah/sah.hpp>
#include <pcaprm/robots/tx90_sah/tx90.hpp>
#include <pcaprm/sampling/adaptive_pca_sampler.hpp>
#include <pcaprm/tasks/task.hpp>
#include <pcaprm/validity/motion_validator.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace {

constexpr int D = 11;
using vec = Eigen::Matrix<double, D, 1>;
using pcaprm::robots::tx90_sah;

std::vector<vec> random_points(std::size_t n, std::uint64_t seed = 42) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<vec> out(n);
    for (auto& p : out)
        for (int i = 0; i < D; ++i)
            p(i) = u(rng);
    return out;
}

// Points spread along a few directions (like free samples in a narrow passage): an anisotropic
// Gaussian cloud around 0.5.
std::vector<vec> anisotropic_points(std::size_t n, std::uint64_t seed = 7) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    vec scale;
    for (int i = 0; i < D; ++i)
        scale(i) = 0.1 / (1.0 + 3.0 * i);
    std::vector<vec> out(n);
    for (auto& p : out)
        for (int i = 0; i < D; ++i)
            p(i) = 0.5 + scale(i) * g(rng);
    return out;
}

pcaprm::tasks::task task_of(int i) {
    static const char* names[] = {"t-object", "yellow-can", "t-object-three-cans"};
    return pcaprm::apps::load_task(names[i]);
}

// --------------------------------------------------------------------------------------------
// PCA

void BM_PcaBoxFromScratch(benchmark::State& state) {
    const auto pts = anisotropic_points(static_cast<std::size_t>(state.range(0)));
    for (auto _ : state) {
        pcaprm::pca_box<D> box(pcaprm::pca<D>(pts), pcaprm::pca_box_options{});
        benchmark::DoNotOptimize(box);
    }
    state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_PcaBoxFromScratch)->Arg(11)->Arg(100)->Arg(1000)->Arg(10000);

void BM_IncrementalCovarianceAdd(benchmark::State& state) {
    const auto pts = anisotropic_points(4096);
    pcaprm::incremental_covariance<D> acc(D);
    std::size_t i = 0;
    for (auto _ : state) {
        acc.add(pts[i++ & 4095]);
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_IncrementalCovarianceAdd);

// The incremental path of Algorithm 1: add one sample to S, then rebuild V_S (eigen-decomposition
// of the running covariance, no pass over S).
void BM_IncrementalPcaBoxUpdate(benchmark::State& state) {
    const auto pts = anisotropic_points(4096);
    pcaprm::incremental_covariance<D> acc(D);
    for (int k = 0; k < 100; ++k)
        acc.add(pts[static_cast<std::size_t>(k)]);
    std::size_t i = 100;
    for (auto _ : state) {
        acc.add(pts[i++ & 4095]);
        pcaprm::pca_box<D> box(pcaprm::pca(acc), pcaprm::pca_box_options{});
        benchmark::DoNotOptimize(box);
    }
}
BENCHMARK(BM_IncrementalPcaBoxUpdate);

void BM_PcaBoxSample(benchmark::State& state) {
    const auto pts = anisotropic_points(1000);
    const pcaprm::pca_box<D> box(pcaprm::pca<D>(pts), pcaprm::pca_box_options{});
    std::mt19937_64 rng(1);
    for (auto _ : state) {
        auto q = box.sample(rng);
        benchmark::DoNotOptimize(q);
    }
}
BENCHMARK(BM_PcaBoxSample);

// --------------------------------------------------------------------------------------------
// Neighbours (k = 10, the planner's default)

template <class Index>
void BM_KnnQuery(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const auto pts = random_points(n);
    const auto queries = random_points(1024, 99);
    Index idx(D);
    for (const auto& p : pts)
        idx.add(p);
    std::vector<pcaprm::neighbor> out;
    std::size_t i = 0;
    for (auto _ : state) {
        idx.k_nearest(queries[i++ & 1023], 10, out);
        benchmark::DoNotOptimize(out.data());
    }
}
BENCHMARK_TEMPLATE(BM_KnnQuery, pcaprm::nanoflann_index<vec>)->Arg(1000)->Arg(10000)->Arg(100000);
BENCHMARK_TEMPLATE(BM_KnnQuery, pcaprm::brute_force_index<vec>)->Arg(1000)->Arg(10000)->Arg(100000);

// Insertion into an index of n points; a fixed n / 10 insertions per run so n stays about n.
template <class Index>
void BM_Insert(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const auto pts = random_points(n);
    const auto extra = random_points(n / 10 + 1, 123);
    Index idx(D);
    for (const auto& p : pts)
        idx.add(p);
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(idx.add(extra[i++ % extra.size()]));
    }
}
BENCHMARK_TEMPLATE(BM_Insert, pcaprm::nanoflann_index<vec>)->Arg(1000)->Iterations(100);
BENCHMARK_TEMPLATE(BM_Insert, pcaprm::nanoflann_index<vec>)->Arg(10000)->Iterations(1000);
BENCHMARK_TEMPLATE(BM_Insert, pcaprm::nanoflann_index<vec>)->Arg(100000)->Iterations(10000);
BENCHMARK_TEMPLATE(BM_Insert, pcaprm::brute_force_index<vec>)->Arg(1000)->Iterations(100);
BENCHMARK_TEMPLATE(BM_Insert, pcaprm::brute_force_index<vec>)->Arg(10000)->Iterations(1000);
BENCHMARK_TEMPLATE(BM_Insert, pcaprm::brute_force_index<vec>)->Arg(100000)->Iterations(10000);

// --------------------------------------------------------------------------------------------
// Kinematics

void BM_Tx90Fk(benchmark::State& state) {
    const auto model = pcaprm::apps::make_tx90_sah(task_of(0));
    const auto cs = random_points(1024);
    std::size_t i = 0;
    for (auto _ : state) {
        auto p =
            pcaprm::robots::tx90::flange_pose(tx90_sah::arm_joints(cs[i++ & 1023]), model.base);
        benchmark::DoNotOptimize(p);
    }
}
BENCHMARK(BM_Tx90Fk);

// All 8 analytic solutions of a reachable flange pose.
void BM_Tx90IkAll(benchmark::State& state) {
    const auto model = pcaprm::apps::make_tx90_sah(task_of(0));
    std::vector<Eigen::Isometry3d> poses;
    for (const auto& c : random_points(1024))
        poses.push_back(model.flange_pose(c));
    std::size_t i = 0;
    for (auto _ : state) {
        auto r = pcaprm::robots::tx90::inverse_kinematics(poses[i++ & 1023], model.base);
        benchmark::DoNotOptimize(r);
    }
}
BENCHMARK(BM_Tx90IkAll);

// One branch, joints 4 and 6 nearest a reference: what the lifts call per sample.
void BM_Tx90IkBranch(benchmark::State& state) {
    const auto t = task_of(0);
    const auto model = pcaprm::apps::make_tx90_sah(t);
    const auto br = model.branch_of(t.goal);
    std::vector<Eigen::Isometry3d> poses;
    for (const auto& c : random_points(1024))
        poses.push_back(model.flange_pose(c));
    std::size_t i = 0;
    for (auto _ : state) {
        auto c = model.with_flange_pose(poses[i++ & 1023], br, t.goal);
        benchmark::DoNotOptimize(c);
    }
}
BENCHMARK(BM_Tx90IkBranch);

void BM_SahControlMapping(benchmark::State& state) {
    const auto cs = random_points(1024);
    std::size_t i = 0;
    for (auto _ : state) {
        auto q = tx90_sah::hand_joints(cs[i++ & 1023]);
        benchmark::DoNotOptimize(q);
    }
}
BENCHMARK(BM_SahControlMapping);

// All 23 link frames (arm + hand) of a configuration: the FK part of a collision check.
void BM_Tx90SahFk(benchmark::State& state) {
    const auto model = pcaprm::apps::make_tx90_sah(task_of(0));
    const auto cs = random_points(1024);
    tx90_sah::frames_type frames;
    std::size_t i = 0;
    for (auto _ : state) {
        model.link_frames(cs[i++ & 1023], frames);
        benchmark::DoNotOptimize(frames);
    }
}
BENCHMARK(BM_Tx90SahFk);

// --------------------------------------------------------------------------------------------
// Collision and motion checks (self-collision level full, the planner's default)

// Configurations near the goal, as the planner samples them: goal + U(-r, r) per control.
std::vector<vec> near_goal(const pcaprm::tasks::task& t, double r, std::size_t n,
                           std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-r, r);
    std::vector<vec> out(n);
    for (auto& c : out) {
        for (int i = 0; i < D; ++i)
            c(i) = std::clamp(t.goal(i) + u(rng), 0.0, 1.0);
    }
    return out;
}

// range(0): task; range(1): 0 goal, 1 uniform random in [0,1]^11, 2 near the goal (+-0.02);
// range(2): the narrow phase, 0 FCL, 1 analytic (geometry/narrow_phase.hpp; issue 18). Counter
// fcl_calls: pair tests per check that reached fcl::collide.
void BM_CollisionCheck(benchmark::State& state) {
    const auto t = task_of(static_cast<int>(state.range(0)));
    auto checker = pcaprm::apps::make_tx90_sah_checker(t);
    const auto narrow = state.range(2) == 0 ? pcaprm::collision::narrow_phase::fcl
                                            : pcaprm::collision::narrow_phase::analytic;
    checker.set_narrow_phase(narrow);
    std::vector<vec> cs;
    if (state.range(1) == 0)
        cs.assign(1024, t.goal);
    else if (state.range(1) == 1)
        cs = random_points(1024);
    else
        cs = near_goal(t, 0.02, 1024, 5);
    std::size_t i = 0, free = 0;
    for (auto _ : state) {
        const bool ok = checker.is_valid(cs[i++ & 1023]);
        free += ok ? 1 : 0;
        benchmark::DoNotOptimize(ok);
    }
    state.counters["free"] =
        benchmark::Counter(static_cast<double>(free), benchmark::Counter::kAvgIterations);
    state.counters["fcl_calls"] = benchmark::Counter(static_cast<double>(checker.fcl_calls()),
                                                     benchmark::Counter::kAvgIterations);
    static const char* where[] = {"goal", "random", "near_goal"};
    state.SetLabel(std::string(t.name) + " " + where[state.range(1)] + " " +
                   pcaprm::collision::to_string(narrow));
}
BENCHMARK(BM_CollisionCheck)->ArgsProduct({{0, 1, 2}, {0, 1, 2}, {0, 1}});

// Obstacle count (issue 19, item 6): t-object plus n (0: none) small boxes (half-sides 0.5-2 cm,
// random orientation, fixed seed), near (around the robot's workspace: centre (-0.4, 0.8, 0.8),
// +-1.25 m in x and y, +-0.5 m in z) or far (50 m away: centre (50, 0, 0), +-5 m). Configurations
// as the planner checks them: alternately near the goal (+-0.02 per control) and near the start
// (+-0.1). range(0): n; range(1): 0 near, 1 far; range(2): 0 is_valid (the broad phase), 1
// is_valid_brute_force (every robot-obstacle pair, as before the broad phase). Counter free: the
// share of free configurations (the same for both paths).
void BM_ObstacleCount(benchmark::State& state) {
    const auto t = task_of(0);
    const auto n = static_cast<std::size_t>(state.range(0));
    const bool far = state.range(1) == 1, brute = state.range(2) == 1;
    auto scene = pcaprm::tasks::scene_primitives(t.obstacles);
    std::mt19937_64 rng(19);
    std::uniform_real_distribution<double> u(-1.0, 1.0), side(0.01, 0.04);
    const Eigen::Vector3d centre =
        far ? Eigen::Vector3d(50.0, 0.0, 0.0) : Eigen::Vector3d(-0.4, 0.8, 0.8);
    const Eigen::Vector3d spread =
        far ? Eigen::Vector3d(5.0, 5.0, 5.0) : Eigen::Vector3d(1.25, 1.25, 0.5);
    for (std::size_t k = 0; k < n; ++k) {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().matrix();
        pose.translation() = centre + spread.cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
        scene.push_back(pcaprm::geometry::primitive::box(
            Eigen::Vector3d(side(rng), side(rng), side(rng)), pose));
    }
    auto checker = pcaprm::collision::make_robot_checker(pcaprm::apps::make_tx90_sah(t), scene,
                                                         pcaprm::robots::tx90_sah_self_pairs());
    const auto at_goal = near_goal(t, 0.02, 512, 5);
    std::vector<vec> cs;
    std::mt19937_64 crng(23);
    std::uniform_real_distribution<double> du(-0.1, 0.1);
    for (std::size_t k = 0; k < 512; ++k) {
        cs.push_back(at_goal[k]);
        vec c;
        for (int i = 0; i < D; ++i)
            c(i) = std::clamp(t.init(i) + du(crng), 0.0, 1.0);
        cs.push_back(c);
    }
    std::size_t i = 0, free = 0;
    for (auto _ : state) {
        const auto& c = cs[i++ & 1023];
        const bool ok = brute ? checker.is_valid_brute_force(c) : checker.is_valid(c);
        free += ok ? 1 : 0;
        benchmark::DoNotOptimize(ok);
    }
    state.counters["free"] =
        benchmark::Counter(static_cast<double>(free), benchmark::Counter::kAvgIterations);
    state.SetLabel(std::to_string(n) + (far ? " far" : " near") +
                   (brute ? " brute force" : " broad phase"));
}
BENCHMARK(BM_ObstacleCount)->ArgsProduct({{0, 10, 100, 1000, 10000}, {0, 1}, {0, 1}});

// Edges of a solved plan (pca sampler, first of seeds 1..50 that solves): real, valid roadmap
// edges of the final path.
std::vector<std::pair<vec, vec>> path_edges(const pcaprm::tasks::task& t) {
    using namespace pcaprm::apps;
    const auto opt = grasp_options_for(t);
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
        const auto r = plan_grasp(t, sampler_kind::pca, seed, opt);
        if (!r.solved()) continue;
        std::vector<std::pair<vec, vec>> out;
        for (std::size_t i = 0; i + 1 < r.path.size(); ++i)
            out.emplace_back(r.path[i], r.path[i + 1]);
        return out;
    }
    return {};
}

// One motion check at the planner's resolution 0.005. range(1) = 0: the edges of a solved path
// (valid, every interior point checked); 1: goal -> a configuration near it (goal + U(-0.03,
// 0.03) per control, free), mostly invalid (early exit). range(2) = 1: the lanes tier forced on
// (batches of 4 through collision/sphere_batch.hpp; off by default for this robot of primitives).
// Counters: checks per motion, fraction valid, time per checked configuration (per_check).
void BM_MotionCheck(benchmark::State& state) {
    const auto t = task_of(static_cast<int>(state.range(0)));
    auto checker = pcaprm::apps::make_tx90_sah_checker(t);
    checker.set_lanes_tier(state.range(2) != 0);
    std::vector<std::pair<vec, vec>> segs;
    if (state.range(1) == 0) {
        segs = path_edges(t);
    } else {
        for (const auto& c : near_goal(t, 0.03, 4096, 11))
            if (checker.is_valid(c)) segs.emplace_back(t.goal, c);
    }
    if (segs.empty()) {
        state.SkipWithError("no segments");
        return;
    }
    const auto space = pcaprm::box_space<D>::unit_cube();
    pcaprm::discrete_motion_validator motion(space, checker, 0.005);
    std::size_t i = 0, valid = 0;
    for (auto _ : state) {
        const auto& [a, b] = segs[i++ % segs.size()];
        const bool ok = motion.is_valid(a, b);
        valid += ok ? 1 : 0;
        benchmark::DoNotOptimize(ok);
    }
    state.counters["checks_per_motion"] = benchmark::Counter(static_cast<double>(motion.checks()) /
                                                             static_cast<double>(motion.motions()));
    state.counters["valid"] =
        benchmark::Counter(static_cast<double>(valid), benchmark::Counter::kAvgIterations);
    state.counters["per_check"] =
        benchmark::Counter(static_cast<double>(motion.checks()),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.SetLabel(std::string(t.name) + (state.range(1) == 0 ? " path edge" : " near goal") +
                   (state.range(2) ? " lanes" : ""));
}
BENCHMARK(BM_MotionCheck)->ArgsProduct({{0, 1}, {0, 1}, {0, 1}});

// One round of Algorithm 1: draw from V_S (rebuilt from the running covariance of S when S has
// changed: an 11 x 11 eigen-decomposition), collision-check it, add it to S if free. S starts as
// the goal plus 49 free configurations near it. Counter free: fraction of rounds that added to S
// (and so cost a V_S rebuild in the next round).
void BM_Algorithm1Round(benchmark::State& state) {
    const auto t = task_of(static_cast<int>(state.range(0)));
    auto checker = pcaprm::apps::make_tx90_sah_checker(t);
    const auto space = pcaprm::box_space<D>::unit_cube();
    std::size_t counter = 0;
    pcaprm::counted_checker<decltype(checker)> counted(checker, counter);
    pcaprm::adaptive_pca_sampler<D> vs(D);
    vs.add(t.goal);
    for (const auto& c : near_goal(t, 0.01, 1 << 16, 3)) {
        if (vs.set_size() >= 50) break;
        if (checker.is_valid(c)) vs.add(c);
    }
    if (!vs.ready()) {
        state.SkipWithError("too few free configurations near the goal");
        return;
    }
    std::mt19937_64 rng(1);
    std::size_t added = 0;
    for (auto _ : state) {
        auto q = vs.sample(space, counted, rng);
        if (q) {
            vs.add(*q);
            ++added;
        }
        benchmark::DoNotOptimize(q);
    }
    state.counters["free"] =
        benchmark::Counter(static_cast<double>(added), benchmark::Counter::kAvgIterations);
    state.counters["checks"] = benchmark::Counter(static_cast<double>(counted.count()),
                                                  benchmark::Counter::kAvgIterations);
    state.SetLabel(std::string(t.name));
}
BENCHMARK(BM_Algorithm1Round)->Arg(0)->Arg(1);

} // namespace

BENCHMARK_MAIN();
