// Micro-benchmarks of the whole-robot check of a URDF robot: the Panda (11 collision meshes,
// 21 checked self pairs) in MotionBenchMaker scenes (data/examples/panda-*.json), with FCL's narrow
// phase alone (/0) and with the analytic one (/1: a mesh's bounding box first, FCL for what
// overlaps; the planners' default); without (/0) and with (/1) the sphere tier before FCL
// (collision/covering_spheres.hpp, the default). Part of bench_micro (its main is in micro.cpp).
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

#include <algorithm>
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

} // namespace
