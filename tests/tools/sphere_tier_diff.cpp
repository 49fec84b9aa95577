// sphere_tier_diff: the checker with its sphere tier (geometry/covering_spheres.hpp) against the
// same checker without it, on many configurations of the shipped scenes (docs/benchmarks.md,
// "Covering spheres"). Built on demand:
//
//   cmake --build build --target sphere_tier_diff
//   build/tests/sphere_tier_diff --problems data/mbm/panda --scenes
//   data/examples/t-object-mesh.json
//       --configurations 40000   (one line)
//
// Per scene, half the configurations uniform in the limits, half near the query's start and goal
// (where clearance is low). A disagreement is printed; exit 1 if there is any. Also printed: the
// share of checks in which some pair reached FCL (tier 2), with and without the tier. With
// --lanes, the checker with the tiers takes its configurations in batches of 4 (valid_lanes).
#include <CLI/CLI.hpp>

#include "json_files.hpp"

#include <pcaprm/apps/grasp.hpp>
#include <pcaprm/apps/robot_planning.hpp>
#include <pcaprm/apps/scene_file.hpp>
#include <pcaprm/apps/task_files.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace {

struct tally {
    std::size_t checks = 0, colliding = 0, disagree = 0, tier2_with = 0, tier2_without = 0,
                tier2_free = 0; // free configurations that reached FCL with the tier
    void print(const std::string& what) const {
        std::printf("%-24s %8zu configurations: %6.2f %% colliding; %zu disagreements; tier 2 "
                    "%.1f %% with spheres (of the free ones %.1f %%), %.1f %% without\n",
                    what.c_str(), checks, 100.0 * double(colliding) / double(checks), disagree,
                    100.0 * double(tier2_with) / double(checks),
                    100.0 * double(tier2_free) /
                        double(std::max<std::size_t>(1, checks - colliding)),
                    100.0 * double(tier2_without) / double(checks));
    }
    void add(const tally& o) {
        checks += o.checks;
        colliding += o.colliding;
        disagree += o.disagree;
        tier2_with += o.tier2_with;
        tier2_without += o.tier2_without;
        tier2_free += o.tier2_free;
    }
};

bool lanes = false; // --lanes: the checker with its tiers checks batches of 4 (valid_lanes)

template <class Checker, class Q, class Draw>
tally compare(Checker with, std::size_t n, Draw&& draw, const std::string& name) {
    Checker without = with;
    with.set_sphere_tier(true);
    with.set_lanes_tier(lanes);
    without.set_sphere_tier(false);
    without.set_lanes_tier(false);
    tally t;
    std::array<Q, 4> batch;
    unsigned verdicts = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const Q q = (!lanes || k % 4 == 0) ? draw(k) : batch[k % 4];
        const std::size_t before = with.exact_checks();
        bool a = false;
        if (lanes) {
            // Batches of 4 consecutive draws: draw ahead, check them at once, then read lane k % 4.
            if (k % 4 == 0) {
                batch[0] = q;
                for (std::size_t l = 1; l < 4; ++l)
                    batch[l] = draw(k + l);
                const std::array<const Q*, 4> p{&batch[0], &batch[1], &batch[2], &batch[3]};
                verdicts = with.valid_lanes(p.data(), 4);
            }
            a = (verdicts >> (k % 4) & 1u) != 0;
        } else {
            a = with.is_valid(q);
        }
        const Q& ref = lanes ? batch[k % 4] : q;
        const bool b = without.is_valid(ref);
        if (b && with.exact_checks() != before) ++t.tier2_free;
        ++t.checks;
        t.colliding += !b;
        if (a != b) {
            ++t.disagree;
            std::printf("DISAGREEMENT %s: configuration %zu: %s with spheres, %s without\n",
                        name.c_str(), k, a ? "free" : "colliding", b ? "free" : "colliding");
        }
    }
    t.tier2_with = with.exact_checks();
    t.tier2_without = without.exact_checks();
    return t;
}

} // namespace

int main(int argc, char** argv) {
    using namespace pcaprm::apps;
    CLI::App app{"sphere_tier_diff: the checker with and without its sphere tier"};
    std::string problems, scenes;
    std::size_t n = 40000;
    std::uint64_t seed = 1;
    app.add_option("--problems", problems, "A folder of URDF scene files")->capture_default_str();
    app.add_option("--scenes", scenes, "TX90 + SAH scene files, comma-separated")
        ->capture_default_str();
    app.add_option("--configurations", n, "Configurations per scene")->capture_default_str();
    app.add_option("--seed", seed, "Seed")->capture_default_str();
    app.add_flag("--lanes", lanes,
                 "Check batches of 4 through the lanes tier (valid_lanes; forced on for the "
                 "TX90 + SAH too) against the checker without spheres one at a time");
    CLI11_PARSE(app, argc, argv);
    tally all;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n01;
    std::size_t start = 0;
    while (start < scenes.size()) {
        const auto end = std::min(scenes.find(',', start), scenes.size());
        const auto file = scenes.substr(start, end - start);
        start = end + 1;
        const auto scene = load_scene(file);
        const auto& t = scene.task;
        const auto r = compare<decltype(make_tx90_sah_checker(t)), configuration>(
            make_tx90_sah_checker(t, pcaprm::robots::self_collision::full,
                                  pcaprm::collision::narrow_phase::analytic),
            n,
            [&](std::size_t k) {
                configuration q;
                if (k % 2) {
                    q = configuration::NullaryExpr(
                        [&] { return std::uniform_real_distribution<double>(0.0, 1.0)(rng); });
                } else {
                    q = k % 4 ? t.goal : t.init;
                    for (Eigen::Index j = 0; j < q.size(); ++j)
                        q[j] += 0.01 * n01(rng);
                }
                return configuration(q.cwiseMax(0.0).cwiseMin(1.0));
            },
            file);
        r.print(std::filesystem::path(file).stem().string());
        all.add(r);
    }
    if (!problems.empty()) {
        for (const auto& f : pcaprm_tools::json_files(problems)) {
            const auto task = load_robot_task(load_scene(f.string()));
            const auto& robot = *task.robot;
            const auto r = compare<decltype(make_robot_task_checker(task)), Eigen::VectorXd>(
                make_robot_task_checker(task), n,
                [&](std::size_t k) {
                    Eigen::VectorXd q(robot.dimension());
                    if (k % 2) {
                        for (Eigen::Index j = 0; j < q.size(); ++j)
                            q[j] = std::uniform_real_distribution<double>(robot.lower()[j],
                                                                          robot.upper()[j])(rng);
                    } else {
                        q = k % 4 ? task.goal : task.init;
                        for (Eigen::Index j = 0; j < q.size(); ++j)
                            q[j] += 0.2 * n01(rng);
                    }
                    return robot.clamp(q);
                },
                f.stem().string());
            r.print(f.stem().string());
            all.add(r);
        }
    }
    all.print("all");
    return all.disagree == 0 ? 0 : 1;
}
