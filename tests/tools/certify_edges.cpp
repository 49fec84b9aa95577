// certify_edges: the certified motion check against dense sampling on many random edges of the
// shipped tasks and URDF scene files (docs/benchmarks.md, "Certified motions"). Built on demand:
//
//   cmake --build build --target certify_edges
//   build/tests/certify_edges --tasks t-object,yellow-can --problems data/mbm/panda --edges 5000
//
// Per scene, edges from random free configurations near the query's goal and start (where
// clearance is low) with steps of two sizes; every edge is certified and sampled at
// --resolution (1e-5 by default: controls or rad) by a checker without the sphere tier (the
// certifier uses it). A certified edge that sampling finds colliding,
// or a collision the configuration checker does not confirm, is a violation: printed, exit 1.
#include <CLI/CLI.hpp>

#include "json_files.hpp"

#include <pcaprm/apps/grasp.hpp>
#include <pcaprm/apps/robot_planning.hpp>
#include <pcaprm/apps/task_files.hpp>
#include <pcaprm/collision/certified_motion.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace {

struct tally {
    std::size_t edges = 0, certified = 0, collision = 0, undecided = 0, dense_colliding = 0,
                violations = 0;
    void print(const std::string& what) const {
        std::printf("%-28s %6zu edges: %6zu certified, %5zu collision, %4zu undecided; dense "
                    "sampling: %5zu colliding; violations %zu\n",
                    what.c_str(), edges, certified, collision, undecided, dense_colliding,
                    violations);
    }
    void add(const tally& o) {
        edges += o.edges;
        certified += o.certified;
        collision += o.collision;
        undecided += o.undecided;
        dense_colliding += o.dense_colliding;
        violations += o.violations;
    }
};

template <class Space, class Checker, class Cert, class Q, class Clamp>
tally run_edges(const Space& space, Checker& checker, Cert& cert, const std::vector<Q>& centres,
                double spread, double step, std::size_t n, double resolution, std::uint64_t seed,
                Clamp clamp, const std::string& name) {
    tally t;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n01;
    for (std::size_t it = 0; it < 200 * n && t.edges < n; ++it) {
        Q a = centres[it % centres.size()];
        const double sp = it % 2 ? spread : 4 * spread;
        for (Eigen::Index k = 0; k < a.size(); ++k)
            a[k] += sp * n01(rng);
        a = clamp(a);
        if (!checker.is_valid(a)) continue;
        Q b = a;
        const double st = it % 3 ? step : 4 * step;
        for (Eigen::Index k = 0; k < b.size(); ++k)
            b[k] += st * n01(rng);
        b = clamp(b);
        ++t.edges;
        const auto c = cert.certify(a, b);
        const bool dense =
            pcaprm::verify_path(space, checker, std::vector<Q>{a, b}, resolution).valid;
        t.dense_colliding += !dense;
        if (c.certified()) {
            ++t.certified;
            if (!dense) {
                ++t.violations;
                std::printf("VIOLATION %s: certified, but sampling at %g finds a collision\n",
                            name.c_str(), resolution);
            }
        } else if (c.status == pcaprm::collision::motion_status::collision) {
            ++t.collision;
            if (checker.is_valid(Q(a + c.t * (b - a)))) {
                ++t.violations;
                std::printf("VIOLATION %s: collision at t = %g that the checker calls free\n",
                            name.c_str(), c.t);
            }
        } else {
            ++t.undecided;
        }
    }
    return t;
}

} // namespace

int main(int argc, char** argv) {
    using namespace pcaprm::apps;
    CLI::App app{"certify_edges: certified motions against dense sampling on random edges"};
    std::string tasks = "t-object,yellow-can", problems;
    std::size_t edges = 1000;
    std::uint64_t seed = 1;
    double resolution = 1e-5;
    app.add_option("--tasks", tasks, "TX90 + SAH tasks")->capture_default_str();
    app.add_option("--problems", problems, "A folder of URDF scene files")->capture_default_str();
    app.add_option("--edges", edges, "Edges per scene")->capture_default_str();
    app.add_option("--seed", seed, "Seed")->capture_default_str();
    app.add_option("--resolution", resolution, "Dense sampling step")->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    tally all;
    std::size_t start = 0;
    while (start < tasks.size()) {
        const auto end = std::min(tasks.find(',', start), tasks.size());
        const auto name = tasks.substr(start, end - start);
        start = end + 1;
        const auto t = load_task(name);
        auto checker = make_tx90_sah_checker(t);
        checker.set_sphere_tier(false); // the reference: FCL and the filters only
        pcaprm::collision::motion_certifier cert(make_tx90_sah_checker(t));
        const auto space = pcaprm::box_space<dimension>::unit_cube();
        const auto r = run_edges(
            space, checker, cert, std::vector<configuration>{t.goal, t.init}, 0.004, 0.003, edges,
            resolution, seed,
            [](const configuration& q) { return configuration(q.cwiseMax(0.0).cwiseMin(1.0)); },
            name);
        r.print(name);
        all.add(r);
    }
    if (!problems.empty()) {
        for (const auto& f : pcaprm_tools::json_files(problems)) {
            const auto task = load_robot_task(load_scene(f.string()));
            auto checker = make_robot_task_checker(task, pcaprm::collision::narrow_phase::fcl);
            checker.set_sphere_tier(false); // the reference: FCL and the filters only
            pcaprm::collision::motion_certifier cert(
                make_robot_task_checker(task, pcaprm::collision::narrow_phase::fcl));
            const auto space = robot_space(*task.robot);
            const auto& robot = *task.robot;
            const auto r = run_edges(
                space, checker, cert, std::vector<Eigen::VectorXd>{task.goal, task.init}, 0.05,
                0.01, edges, resolution, seed,
                [&](const Eigen::VectorXd& q) { return robot.clamp(q); }, f.stem().string());
            r.print(f.stem().string());
            all.add(r);
        }
    }
    all.print("all");
    return all.violations == 0 ? 0 : 1;
}
