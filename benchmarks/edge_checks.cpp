// Where a query's collision checks go, per edge evaluation (issue 18 item 2; docs/benchmarks.md,
// "Fewer motion checks"): `strict`, PCA, the runs seeded as bench_table1's run_seed(1, i), each
// path re-checked by verify_path. Per task: the median time and checks, and means of the samples,
// the motions (failed ones and their checks), the edges removed, the roadmap and the final path's
// edges with what checking them costs at the planning and the final-path resolution. Not built by
// CMake (one TU over apps/grasp.hpp, ~80 s):
//
//   g++ -std=c++20 -O3 -DNDEBUG -I include -I /usr/include/eigen3
//       benchmarks/edge_checks.cpp -o edge_checks -lfcl -lccd       (one command)
//   PCAPRM_DATA_DIR=$PWD/data ./edge_checks MODE [RUNS [TASK|all [NEIGHBOURS [LAZY_SCREEN]]]]
//
// MODE: 0 eager, 1 screened, 2 screened connecting within a component too, 3 lazy.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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
    const int mode = argc > 1 ? std::atoi(argv[1]) : 0;
    const int runs = argc > 2 ? std::atoi(argv[2]) : 72;
    const char* only = argc > 3 ? argv[3] : nullptr;
    const int k = argc > 4 ? std::atoi(argv[4]) : 0;
    for (const char* name : {"t-object", "yellow-can"}) {
        if (only && std::strcmp(only, name) != 0 && std::strcmp(only, "all") != 0) continue;
        const auto scene = apps::load_task_scene(name);
        const auto& t = scene.task;
        auto o = apps::profile_options(apps::grasp_profile::strict, scene, apps::sampler_kind::pca);
        o.prm.edges = mode == 0   ? edge_evaluation::eager
                      : mode == 3 ? edge_evaluation::lazy
                                  : edge_evaluation::screened;
        if (mode == 2) o.prm.roadmap.connect_same_component = true;
        if (k > 0) o.prm.roadmap.neighbors = k;
        if (argc > 5) o.prm.lazy_screen = std::atof(argv[5]);
        std::vector<double> times, checks;
        std::size_t solved = 0, verified = 0;
        double samples = 0, motions = 0, mconf = 0, fmot = 0, fconf = 0, lrej = 0, rej = 0,
               nodes = 0, edges = 0, pcs = 0, pc = 0, pf = 0, pe = 0;
        for (int r = 0; r < runs; ++r) {
            const auto t0 = clk::now();
            auto res = apps::plan_grasp(t, apps::sampler_kind::pca, run_seed(1, r), o);
            times.push_back(std::chrono::duration<double>(clk::now() - t0).count());
            if (!res.path.empty()) {
                const auto sp = box_space<11>::unit_cube();
                for (std::size_t i = 1; i < res.path.size(); ++i) {
                    const double d = sp.distance(res.path[i - 1], res.path[i]);
                    pc += double(
                        motion_parts(d, o.prm.resolution, motion_subdivision::resolution, 1 << 30) -
                        1);
                    pf += double(motion_parts(d, o.prm.resolution / o.prm.verify_factor,
                                              motion_subdivision::resolution, 1 << 30) -
                                 1);
                    pe += 1;
                }
                ++solved;
                verified +=
                    apps::verify_path(t, o.level, res.path, apps::strict_verification_resolution)
                        .valid;
            }
            samples += res.samples;
            checks.push_back(res.collision_checks);
            motions += res.motion_checks;
            mconf += res.motion_config_checks;
            fmot += res.failed_motions;
            fconf += res.failed_motion_config_checks;
            lrej += res.lazy_rejected_edges;
            rej += res.rejected_edges;
            nodes += res.nodes;
            edges += res.edges;
            pcs += res.pca_set_size;
        }
        const double n = runs;
        std::printf("  path edges %.1f, coarse checks on path %.0f, fine %.0f\n", pe / n, pc / n,
                    pf / n);
        std::printf("%s mode %d: median %.4f s, %zu/%d solved, %zu verified; median checks %.0f; "
                    "mean: samples %.0f, motions %.0f (failed %.0f), motion checks %.0f (in failed "
                    "%.0f), lazy rej %.1f, fine rej %.1f, nodes %.0f edges %.0f S %.0f\n",
                    name, mode, bench::median_of(times), solved, runs, verified, bench::median_of(checks), samples / n,
                    motions / n, fmot / n, mconf / n, fconf / n, lrej / n, rej / n, nodes / n,
                    edges / n, pcs / n);
    }
}
