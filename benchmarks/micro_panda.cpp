// Micro-benchmarks of the whole-robot check of a URDF robot: the Panda (11 collision meshes,
// 21 checked self pairs) in MotionBenchMaker scenes (data/examples/panda-*.json), with FCL's narrow
// phase alone (/0) and with the analytic one (/1: a mesh's bounding box first, FCL for what
// overlaps; the planners' default); without (/0) and with (/1) the sphere tier before FCL
// (geometry/covering_spheres.hpp, the default). Part of bench_micro (its main is in micro.cpp).
//
//   bench_micro --benchmark_filter=Panda --benchmark_repetitions=5
//
// Configurations: per scene, 500 evenly spaced on the straight line start -> goal (where a
// planner's first edge checks go) and 500 uniform in the joint limits (fixed seed), visited in a
// fixed shuffled order, so every run measures the same inputs. Counters: the share of colliding
// configurations, FCL's calls and sphere-tier pair tests per check, the share of checks in which
// some pair reached FCL (tier2), and the time per check.
#include <benchmark/benchmark.h>

#include <pcaprm/apps/robot_planning.hpp>
#include <pcaprm/apps/scene_file.hpp>
#include <pcaprm/apps/task_files.hpp>
#include <pcaprm/validity/motion_validator.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

namespace {

const char* const panda_scenes[] = {"panda-table-pick", "panda-bookshelf"};

struct panda_case {
    pcaprm::apps::robot_task task;
    std::vector<Eigen::VectorXd> configurations;
};

const panda_case& panda_scene(std::size_t i) {
    static std::vector<panda_case> cases = [] {
        std::vector<panda_case> out;
        for (const char* name : panda_scenes) {
            const auto file =
                pcaprm::apps::data_directory() / "examples" / (std::string(name) + ".json");
            panda_case c{pcaprm::apps::load_robot_task(pcaprm::apps::load_scene(file.string())),
                         {}};
            std::mt19937_64 rng(7);
            const auto& r = *c.task.robot;
            for (int k = 0; k < 500; ++k)
                c.configurations.push_back(c.task.init + (k / 499.0) * (c.task.goal - c.task.init));
            for (int k = 0; k < 500; ++k) {
                Eigen::VectorXd q(r.dimension());
                for (Eigen::Index j = 0; j < q.size(); ++j)
                    q[j] = std::uniform_real_distribution<double>(r.lower()[j], r.upper()[j])(rng);
                c.configurations.push_back(q);
            }
            std::shuffle(c.configurations.begin(), c.configurations.end(), rng);
            out.push_back(std::move(c));
        }
        return out;
    }();
    return cases.at(i);
}

void BM_PandaCheck(benchmark::State& state) {
    const auto& c = panda_scene(static_cast<std::size_t>(state.range(0)));
    // range(1): the narrow phase, 0 FCL only, 1 analytic (a mesh's bounding box first).
    auto checker = pcaprm::apps::make_robot_task_checker(
        c.task, state.range(1) ? pcaprm::collision::narrow_phase::analytic
                               : pcaprm::collision::narrow_phase::fcl);
    // range(2): the sphere tier (covering spheres before the exact tests) off (0) or on (1).
    checker.set_sphere_tier(state.range(2) != 0);
    std::size_t k = 0, colliding = 0, n = 0;
    for (auto _ : state) {
        const bool ok = checker.is_valid(c.configurations[k]);
        benchmark::DoNotOptimize(ok);
        colliding += ok ? 0 : 1;
        ++n;
        k = (k + 1) % c.configurations.size();
    }
    state.counters["colliding"] = static_cast<double>(colliding) / static_cast<double>(n);
    state.counters["fcl_calls"] = static_cast<double>(checker.fcl_calls()) / static_cast<double>(n);
    state.counters["sphere_tests"] =
        static_cast<double>(checker.sphere_tests()) / static_cast<double>(n);
    // The share of checks in which some pair reached FCL (tier 2).
    state.counters["tier2"] = static_cast<double>(checker.exact_checks()) / static_cast<double>(n);
    state.SetLabel(std::string(panda_scenes[state.range(0)]) +
                   (state.range(1) ? " analytic" : " fcl") + (state.range(2) ? " spheres" : ""));
}
BENCHMARK(BM_PandaCheck)->ArgsProduct({{0, 1}, {0, 1}, {0, 1}});

// The same configurations, FK only (the kinematics' share of a check).
void BM_PandaFk(benchmark::State& state) {
    const auto& c = panda_scene(0);
    pcaprm::robots::urdf_robot::frames_type frames(c.task.robot->link_count());
    std::size_t k = 0;
    for (auto _ : state) {
        c.task.robot->link_frames(c.configurations[k], frames);
        benchmark::DoNotOptimize(frames.data());
        k = (k + 1) % c.configurations.size();
    }
}
BENCHMARK(BM_PandaFk);

// FK of 4 configurations at once (robots/frame_lanes.hpp, the lanes tier's FK); time per batch.
void BM_PandaFkLanes(benchmark::State& state) {
    const auto& c = panda_scene(0);
    std::vector<pcaprm::robots::frame_lanes<4>> lanes;
    std::size_t k = 0;
    for (auto _ : state) {
        std::array<const Eigen::VectorXd*, 4> q{};
        for (std::size_t l = 0; l < 4; ++l)
            q[l] = &c.configurations[(k + l) % c.configurations.size()];
        c.task.robot->link_frames_lanes<4>(q.data(), lanes);
        benchmark::DoNotOptimize(lanes.data());
        k = (k + 4) % c.configurations.size();
    }
    state.counters["per_configuration"] =
        benchmark::Counter(4.0 * static_cast<double>(state.iterations()),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PandaFkLanes);

// Motion checks at the planners' 0.01 rad: 300 edges between free configurations (a uniform one
// and one within U(-0.5, 0.5) rad per joint of it, fixed seed), as the planners' edges are.
// range(1) = 1: the lanes tier (batches of 4 in bisection order, collision/sphere_batch.hpp; the
// default), 0: one configuration at a time through is_valid. Counters: the time per checked
// configuration (per_check), checks per motion, the share of configurations the lanes alone proved
// free, FCL calls per check.
void BM_PandaMotion(benchmark::State& state) {
    const auto& c = panda_scene(static_cast<std::size_t>(state.range(0)));
    auto checker = pcaprm::apps::make_robot_task_checker(c.task);
    const auto& r = *c.task.robot;
    std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> edges;
    std::mt19937_64 rng(17);
    while (edges.size() < 300) {
        Eigen::VectorXd a(r.dimension()), b(r.dimension());
        for (Eigen::Index j = 0; j < a.size(); ++j) {
            a[j] = std::uniform_real_distribution<double>(r.lower()[j], r.upper()[j])(rng);
            b[j] = a[j] + std::uniform_real_distribution<double>(-0.5, 0.5)(rng);
        }
        b = r.clamp(b);
        if (checker.is_valid(a) && checker.is_valid(b)) edges.emplace_back(a, b);
    }
    checker.set_lanes_tier(state.range(1) != 0);
    const std::size_t fcl0 = checker.fcl_calls(), free0 = checker.lanes_free();
    const auto space = pcaprm::apps::robot_space(r);
    pcaprm::discrete_motion_validator motion(space, checker, 0.01);
    std::size_t i = 0, valid = 0;
    for (auto _ : state) {
        const auto& [a, b] = edges[i++ % edges.size()];
        const bool ok = motion.is_valid(a, b);
        valid += ok ? 1 : 0;
        benchmark::DoNotOptimize(ok);
    }
    const auto checks = static_cast<double>(motion.checks());
    state.counters["per_check"] =
        benchmark::Counter(checks, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["checks_per_motion"] =
        benchmark::Counter(checks / static_cast<double>(motion.motions()));
    state.counters["valid"] =
        benchmark::Counter(static_cast<double>(valid), benchmark::Counter::kAvgIterations);
    state.counters["lanes_free"] =
        benchmark::Counter(static_cast<double>(checker.lanes_free() - free0) / checks);
    state.counters["fcl_calls"] =
        benchmark::Counter(static_cast<double>(checker.fcl_calls() - fcl0) / checks);
    state.SetLabel(std::string(panda_scenes[state.range(0)]) +
                   (state.range(1) ? " lanes" : " one at a time"));
}
BENCHMARK(BM_PandaMotion)->ArgsProduct({{0, 1}, {0, 1}});

} // namespace
