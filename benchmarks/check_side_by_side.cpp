// Before/after of issue 18's checker work, one program compiled against two trees: the check cost
// (goal, uniform random, near the goal; 1,024 configurations each, median of 5 passes) and the
// planning time (strict, PCA, 72 runs per task, seeds as bench_table1's run_seed(1, i), strict
// re-check of every path) of the tree it is compiled against. Not built by CMake: it has to
// compile against an older include/ too (docs/benchmarks.md, "The exact check, cheaper"):
//
//   git -C REPO archive 050b7a1 include | tar -x -C old
//   g++ -std=c++20 -O3 -DNDEBUG -I old/include -I /usr/include/eigen3
//       benchmarks/check_side_by_side.cpp -o before -lfcl -lccd        (one command)
//   g++ -std=c++20 -O3 -DNDEBUG -DNEW -I include -I /usr/include/eigen3
//       benchmarks/check_side_by_side.cpp -o after -lfcl -lccd         (one command)
//   export PCAPRM_DATA_DIR=$PWD/data
//   for i in 1 2 3; do ./before; ./after 0; ./after 1; done   # after: 0 fcl, 1 analytic
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <pcaprm/apps/grasp.hpp>
#include <pcaprm/apps/grasp_profiles.hpp>
#include <pcaprm/apps/scene_file.hpp>
#include <pcaprm/apps/task_files.hpp>
#include <random>
#include <string>
#include <vector>

#include "seeds.hpp"
using namespace pcaprm;
using clk = std::chrono::steady_clock;
using bench::run_seed;
int main(int argc, char** argv) {
    const int narrow = argc > 1 ? std::atoi(argv[1]) : 0;
    const int runs = argc > 2 ? std::atoi(argv[2]) : 72;
    for (const char* name : {"t-object", "yellow-can", "t-object-three-cans"}) {
        const auto scene = apps::load_task_scene(name);
        const auto& t = scene.task;
        // check cost: goal, random, near goal (+-0.02), 1024 each, 200 passes, median of 5 repeats
        auto checker = apps::make_tx90_sah_checker(t);
#ifdef NEW
        checker.set_narrow_phase(narrow ? collision::narrow_phase::analytic
                                        : collision::narrow_phase::fcl);
#endif
        std::mt19937_64 rng(5);
        std::uniform_real_distribution<double> u(0, 1), s(-0.02, 0.02);
        std::vector<robots::tx90_sah::configuration> sets[3];
        for (int k = 0; k < 1024; ++k) {
            sets[0].push_back(t.goal);
            robots::tx90_sah::configuration q, n;
            for (int i = 0; i < 11; ++i) {
                q(i) = u(rng);
                n(i) = std::clamp(t.goal(i) + s(rng), 0.0, 1.0);
            }
            sets[1].push_back(q);
            sets[2].push_back(n);
        }
        std::printf("%s check ns:", name);
        for (auto& set : sets) {
            std::vector<double> reps;
            for (int r = 0; r < 5; ++r) {
                std::size_t f = 0;
                const auto t0 = clk::now();
                for (int p = 0; p < 100; ++p)
                    for (auto& c : set)
                        f += checker.is_valid(c);
                reps.push_back(std::chrono::duration<double, std::nano>(clk::now() - t0).count() /
                               (100.0 * set.size()));
                if (f == 12345) std::printf("!");
            }
            std::printf(" %.0f", bench::median_of(reps));
        }
        if (std::string(name) == "t-object-three-cans") {
            std::printf("\n");
            continue;
        }
        auto o = apps::profile_options(apps::grasp_profile::strict, scene, apps::sampler_kind::pca);
#ifdef NEW
        o.narrow = narrow ? collision::narrow_phase::analytic : collision::narrow_phase::fcl;
#endif
        std::vector<double> times;
        std::size_t solved = 0, verified = 0, samples = 0, checks = 0;
        for (int r = 0; r < runs; ++r) {
            const auto t0 = clk::now();
            auto res = apps::plan_grasp(t, apps::sampler_kind::pca, run_seed(1, r), o);
            times.push_back(std::chrono::duration<double>(clk::now() - t0).count());
            if (!res.path.empty()) {
                ++solved;
                verified +=
                    apps::verify_path(t, o.level, res.path, apps::strict_verification_resolution)
                        .valid;
            }
            samples += res.samples;
            checks += res.collision_checks;
        }
        std::printf(" | plan median %.4f s, %zu/%d solved, %zu verified, samples %zu, checks %zu\n",
                    bench::median_of(times), solved, runs, verified, samples, checks);
    }
}
