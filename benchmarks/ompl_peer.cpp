// OMPL's planners and ours side by side on the TX90 + SAH tasks: the same 11-D control space
// ([0, 1]^11 as an ompl::base::RealVectorStateSpace), the same checker (a fresh
// make_tx90_sah_checker per run as the StateValidityChecker, with our planners' narrow phase), the
// same motion resolution (0.005 control units, as a fraction of the space's extent), the same time
// budget per run.
//
//   bench_ompl_peer --runs 10 --time 5 --json peer.json --ompl-log peer.log
//   bench_ompl_peer --probe 400      (no planning: the goal pocket as OMPL sees it)
//   bench_ompl_peer --range 0.01 --stddev 0.02 ...   (OMPL parameters scaled to the pocket)
//
// OMPL's generators are seeded once from --seed (OMPL ignores later setSeed calls), ours per run.
// Runs are interleaved (run-major: every planner does run i before any does run i + 1) so machine
// drift affects all alike; single-threaded. Our planners stop at 40,000 collision-checked samples
// or the time budget's end, whichever comes first (the time budget is checked after the run:
// a run that took longer counts as failed).
#include <CLI/CLI.hpp>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <pcaprm/ompl/planners.hpp>
#include <pcaprm/ompl/region_prm_planner.hpp>

#include "bench_common.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

constexpr int D = 11;

// The checker of the task behind OMPL's interface, with the narrow phase our planners use
// (grasp_options' default), so both sides check alike; counts calls.
class fcl_validity : public ob::StateValidityChecker {
public:
    fcl_validity(const ob::SpaceInformationPtr& si, const pcaprm::tasks::task& t)
        : ob::StateValidityChecker(si),
          checker_(pcaprm::apps::make_tx90_sah_checker(t, pcaprm::robots::self_collision::full,
                                                       pcaprm::apps::grasp_options{}.narrow)) {}
    bool isValid(const ob::State* s) const override {
        ++calls_;
        const auto* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        bench::configuration c;
        for (int i = 0; i < D; ++i)
            c(i) = v[i];
        return checker_.is_valid(c);
    }
    [[nodiscard]] std::size_t calls() const { return calls_; }

private:
    mutable pcaprm::apps::tx90_sah_checker checker_;
    mutable std::size_t calls_ = 0;
};

struct ompl_planner {
    std::string name;
    std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&, const pcaprm::tasks::task&)> make;
    std::function<ob::ValidStateSamplerPtr(const ob::SpaceInformation*)> sampler; // empty: default
};

// OMPL's defaults scale with the space's extent (sqrt(11) = 3.32 here): range 0.2 * 3.32 = 0.66,
// Gaussian / bridge std dev 0.1 * 3.32 = 0.33, BiTRRT frontier threshold 0.01 * 3.32 = 0.033. No
// straight motion of 0.05 or more leaves the t-object goal (0 of 400 random directions), so
// --range and --stddev let the comparison be about the planners rather than the defaults
// (docs/benchmarks.md reports both).
struct ompl_tuning {
    double range = 0.0;  // 0: OMPL's default
    double stddev = 0.0; // 0: OMPL's default
};

// The planners themselves come from the list bench_mbm shares (ompl/planners.hpp).

std::vector<ompl_planner> ompl_planners(const ompl_tuning& tu) {
    const auto prm = [](const ob::SpaceInformationPtr& si, const pcaprm::tasks::task&) {
        return pcaprm::ompl_bridge::make_planner("prm", si);
    };
    const auto with_stddev = [tu](auto sampler) {
        if (tu.stddev > 0) sampler->setStdDev(tu.stddev);
        return sampler;
    };
    return {
        {"ompl_prm_uniform", prm,
         [](const ob::SpaceInformation* si) {
             return std::make_shared<ob::UniformValidStateSampler>(si);
         }},
        {"ompl_prm_gaussian", prm,
         [with_stddev](const ob::SpaceInformation* si) {
             return with_stddev(std::make_shared<ob::GaussianValidStateSampler>(si));
         }},
        {"ompl_prm_bridge", prm,
         [with_stddev](const ob::SpaceInformation* si) {
             return with_stddev(std::make_shared<ob::BridgeTestValidStateSampler>(si));
         }},
        // LazyPRM: setRange before anything calls setMaxNearestNeighbors (that binds range 0).
        {"ompl_lazyprm",
         [tu](const ob::SpaceInformationPtr& si, const pcaprm::tasks::task&) {
             return pcaprm::ompl_bridge::make_planner("lazyprm", si, tu.range);
         },
         {}},
        {"ompl_rrtconnect",
         [tu](const ob::SpaceInformationPtr& si, const pcaprm::tasks::task&) {
             return pcaprm::ompl_bridge::make_planner("rrtconnect", si, tu.range);
         },
         {}},
        // BiTRRT rejects "non-frontier" nodes (closer than the frontier threshold) once they
        // exceed a share of the frontier ones: with a range below the threshold it adds no node.
        {"ompl_bitrrt",
         [tu](const ob::SpaceInformationPtr& si, const pcaprm::tasks::task&) {
             return pcaprm::ompl_bridge::make_planner("bitrrt", si, tu.range);
         },
         {}},
        {"ompl_regionprm", // pcaprm's region PRM through OMPL's Planner interface (identity pos)
         [](const ob::SpaceInformationPtr& si, const pcaprm::tasks::task&) {
             return pcaprm::ompl_bridge::make_region_prm(si);
         },
         {}},
        // The same, with the flagship's wrist regions, lifts and strict profile: what pcaprm_pca
        // runs natively, behind OMPL's Planner interface (same 40,000-sample budget).
        {"ompl_regionprm_wrist",
         [](const ob::SpaceInformationPtr& si, const pcaprm::tasks::task& t) -> ob::PlannerPtr {
             using namespace pcaprm::apps;
             // The task's file: the profile's rows, then the file's for it (planner.profiles).
             const auto o =
                 profile_options(grasp_profile::strict, load_task_scene(t.name), sampler_kind::pca);
             using planner = pcaprm::ompl_bridge::region_prm_planner<grasp_regions,
                                                                     pcaprm::pca_sampling<11>, 11>;
             return std::make_shared<planner>(
                 si, make_grasp_regions(t, o),
                 pcaprm::pca_sampling<11>(
                     pcaprm::pca_box_options{o.half_width_sigmas, o.min_half_width}, 0,
                     o.pca_window),
                 o.prm, "RegionPRM-wrist");
         },
         {}},
        {"ompl_kpiece1",
         [tu](const ob::SpaceInformationPtr& si, const pcaprm::tasks::task&) {
             return pcaprm::ompl_bridge::make_planner("kpiece1", si, tu.range);
         },
         {}},
    };
}

bench::record run_ompl(const ompl_planner& p, const bench::job& j, double time_budget,
                       double resolution) {
    const auto task = pcaprm::apps::load_task(j.task);
    auto space = std::make_shared<ob::RealVectorStateSpace>(D);
    space->setBounds(0.0, 1.0);
    og::SimpleSetup ss(space);
    const auto si = ss.getSpaceInformation();
    auto validity = std::make_shared<fcl_validity>(si, task);
    ss.setStateValidityChecker(validity);
    // OMPL's resolution is a fraction of the space's maximum extent (sqrt(11) here).
    si->setStateValidityCheckingResolution(resolution / space->getMaximumExtent());
    if (p.sampler) si->setValidStateSamplerAllocator(p.sampler);
    ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
    for (int i = 0; i < D; ++i) {
        start[static_cast<unsigned>(i)] = task.init(i);
        goal[static_cast<unsigned>(i)] = task.goal(i);
    }
    ss.setStartAndGoalStates(start, goal);
    ss.setPlanner(p.make(si, task));
    ss.setup();
    const auto t0 = bench::clock_type::now();
    const ob::PlannerStatus st = ss.solve(time_budget);
    bench::record r;
    r.j = j;
    r.time_s = std::chrono::duration<double>(bench::clock_type::now() - t0).count();
    r.solved = st == ob::PlannerStatus::EXACT_SOLUTION;
    r.status = st.asString();
    ob::PlannerData pd(si);
    ss.getPlannerData(pd);
    r.nodes = pd.numVertices();
    r.edges = pd.numEdges();
    r.collision_checks = validity->calls();
    if (r.solved) {
        const auto& path = ss.getSolutionPath();
        r.path_waypoints = path.getStateCount();
        r.path_length = path.length();
    }
    return r;
}

// --probe: what the OMPL setup sees of a task, without planning. The motion resolution OMPL
// derives, start and goal validity, the free share of uniform samples, and, at each distance r,
// the share of `directions` random straight motions from the start (the goal) that are valid:
// how far a planner's step can reach out of the grasp goal's pocket.
void probe(const std::string& task_name, double resolution, std::size_t directions) {
    const auto task = pcaprm::apps::load_task(task_name);
    auto space = std::make_shared<ob::RealVectorStateSpace>(D);
    space->setBounds(0.0, 1.0);
    const auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<fcl_validity>(si, task));
    si->setStateValidityCheckingResolution(resolution / space->getMaximumExtent());
    si->setup();
    ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space), q(space);
    for (int i = 0; i < D; ++i) {
        start[static_cast<unsigned>(i)] = task.init(i);
        goal[static_cast<unsigned>(i)] = task.goal(i);
    }
    std::printf("\n%s: longest valid segment %.5f control units; start valid %d, goal valid %d, "
                "straight start-goal motion valid %d\n",
                task_name.c_str(), space->getLongestValidSegmentLength(), si->isValid(start.get()),
                si->isValid(goal.get()), si->checkMotion(start.get(), goal.get()));
    ompl::RNG rng;
    std::size_t free = 0;
    constexpr std::size_t uniform_draws = 4000;
    const auto sampler = space->allocDefaultStateSampler();
    for (std::size_t k = 0; k < uniform_draws; ++k) {
        sampler->sampleUniform(q.get());
        free += si->isValid(q.get()) ? 1 : 0;
    }
    std::printf("uniform samples free: %.1f%% of %zu\n",
                100.0 * static_cast<double>(free) / static_cast<double>(uniform_draws),
                uniform_draws);
    std::printf("valid straight motions of length r (%zu random directions, clipped to the "
                "bounds):\n%-6s",
                directions, "r");
    const double radii[] = {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.66};
    for (const double r : radii)
        std::printf(" %7.3f", r);
    std::printf("\n");
    for (const auto* c : {&start, &goal}) {
        std::printf("%-6s", c == &start ? "start" : "goal");
        for (const double r : radii) {
            std::size_t valid = 0;
            for (std::size_t k = 0; k < directions; ++k) {
                Eigen::VectorXd d(D);
                for (int i = 0; i < D; ++i)
                    d(i) = rng.gaussian01();
                d.normalize();
                for (int i = 0; i < D; ++i)
                    q[static_cast<unsigned>(i)] =
                        std::clamp((*c)[static_cast<unsigned>(i)] + r * d(i), 0.0, 1.0);
                valid += si->isValid(q.get()) && si->checkMotion(c->get(), q.get()) ? 1 : 0;
            }
            std::printf(" %6.1f%%",
                        100.0 * static_cast<double>(valid) / static_cast<double>(directions));
        }
        std::printf("\n");
    }
}

// The side-by-side table: per task and planner, success, median and p90 time (failed runs
// count as infinite), median collision checks and path length.
void print_peer(const std::vector<bench::record>& records, const nlohmann::json& config) {
    const auto tasks = config.at("tasks").get<std::vector<std::string>>();
    const auto names = config.at("planners").get<std::vector<std::string>>();
    std::printf("%zu runs per cell, time budget %.1f s, resolution %.4g, our max %zu samples\n",
                config.at("runs").get<std::size_t>(), config.at("time").get<double>(),
                config.at("resolution").get<double>(), config.at("max_samples").get<std::size_t>());
    for (const auto& t : tasks) {
        std::printf("\n%s\n%-20s %6s %10s %10s %12s %10s\n", t.c_str(), "planner", "succ",
                    "med t [s]", "p90 t [s]", "med checks", "med len");
        for (const auto& n : names) {
            std::vector<double> times, checks, lens;
            std::size_t ok = 0, all = 0;
            for (const auto& r : records) {
                if (r.j.task != t || r.j.sampler != n) continue;
                ++all;
                times.push_back(r.solved ? r.time_s : INFINITY);
                checks.push_back(static_cast<double>(r.collision_checks));
                if (r.solved) {
                    ++ok;
                    lens.push_back(r.path_length);
                }
            }
            if (all == 0) continue;
            std::printf("%-20s %5.0f%% %10.3f %10.3f %12.0f %10.3f\n", n.c_str(),
                        100.0 * static_cast<double>(ok) / static_cast<double>(all),
                        bench::median(times), bench::quantile(times, 0.9), bench::median(checks),
                        bench::median(lens));
        }
    }
    std::printf("(times of failed runs count as infinite in the median and p90)\n");
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"OMPL planners and pcaprm on the TX90 + SAH tasks, same checker and budget"};
    std::string ours_arg = "pca,gaussian,bridge,growth-region", omplp_arg = "all";
    std::size_t max_samples = 40000;
    double time_budget = 5.0, resolution = 0.005;
    bench::experiment_options ex{.runs = 10};
    bench::run_options ro;
    ro.threads = 1; // timed runs: one at a time unless asked
    bench::add_experiment_options(app, ex, "Runs per task and planner");
    app.add_option("--ours", ours_arg, "Our samplers (pcaprm region PRM)")->capture_default_str();
    app.add_option("--ompl", omplp_arg, "OMPL planners (names without ompl_, or all)")
        ->capture_default_str();
    app.add_option("--time", time_budget, "Time budget per run [s] (at most 86400, as bench_mbm)")
        ->check(pcaprm::apps::positive_number())
        ->check(CLI::Range(0.0, 86400.0))
        ->capture_default_str();
    app.add_option("--max-samples", max_samples,
                   "Our sample budget (as --set max_samples: 1 to 10^9)")
        ->check(bench::max_samples_check())
        ->capture_default_str();
    app.add_option("--resolution", resolution, "Motion resolution [control units]")
        ->check(pcaprm::apps::positive_number())
        ->capture_default_str();
    ompl_tuning tuning;
    app.add_option("--range", tuning.range,
                   "OMPL range of LazyPRM, RRTConnect, BiTRRT, KPIECE1 [control units]; 0: OMPL's")
        ->check(pcaprm::apps::non_negative_number())
        ->capture_default_str();
    app.add_option("--stddev", tuning.stddev,
                   "Std dev of OMPL's Gaussian / bridge samplers [control units]; 0: OMPL's")
        ->check(pcaprm::apps::non_negative_number())
        ->capture_default_str();
    std::size_t probe_directions = 0;
    app.add_option("--probe", probe_directions,
                   "Do not plan: print what the OMPL setup sees of each task, with this many "
                   "random directions per distance")
        ->check(pcaprm::apps::count_in(1, 1'000'000));
    bench::add_run_options(app, ro, "OMPL benchmark log (FILE.<task>.log if several)");
    if (const auto code = bench::parse_command_line(app, argc, argv)) return *code;
    if (probe_directions > 0) {
        ompl::RNG::setSeed(static_cast<std::uint32_t>(bench::splitmix64(ex.seed) & 0xffffffffu) |
                           1u);
        try {
            for (const auto& t : bench::task_list(ex.tasks))
                probe(t, resolution, probe_directions);
        } catch (const std::exception& e) {
            std::cerr << "error: " << e.what() << "\n";
            return 2;
        }
        return 0;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    // OMPL seeds its generators once per process (setSeed after the first RNG is ignored), so
    // OMPL runs are reproducible as a sequence for a given --seed (and --threads 1), not one by
    // one.
    ompl::RNG::setSeed(static_cast<std::uint32_t>(bench::splitmix64(ex.seed) & 0xffffffffu) | 1u);

    std::vector<ompl_planner> theirs;
    const auto wanted = bench::split(omplp_arg);
    for (auto& p : ompl_planners(tuning))
        if (omplp_arg == "all" ||
            std::find(wanted.begin(), wanted.end(), p.name.substr(5)) != wanted.end())
            theirs.push_back(p);
    for (const auto& w : wanted)
        if (w != "all" && std::none_of(theirs.begin(), theirs.end(), [&](const ompl_planner& p) {
                return p.name.substr(5) == w;
            })) {
            std::cerr << "error: unknown OMPL planner " << w << "\n";
            return 2;
        }
    bench::experiment e;
    e.name = "ompl_peer";
    e.make_jobs = [&](nlohmann::json& config) {
        const auto tasks = bench::task_list(ex.tasks);
        std::vector<std::string> names;
        for (const auto& s : bench::split(ours_arg)) {
            if (!pcaprm::apps::sampler_kind_from_name(s))
                throw std::invalid_argument("unknown sampler " + s);
            names.push_back("pcaprm_" + s);
        }
        for (const auto& p : theirs)
            names.push_back(p.name);
        bench::check_total_runs({ex.runs, tasks.size(), names.size()},
                                "--runs " + std::to_string(ex.runs) + " x " +
                                    std::to_string(tasks.size()) + " tasks x " +
                                    std::to_string(names.size()) + " planners");
        // Run-major: every planner does run i before any does run i + 1 (machine drift).
        std::vector<bench::job> all;
        for (std::size_t r = 0; r < ex.runs; ++r)
            for (const auto& t : tasks)
                for (const auto& n : names)
                    all.push_back(bench::job{all.size(),
                                             t,
                                             n,
                                             "strict",
                                             r,
                                             bench::run_seed(ex.seed, r),
                                             10,
                                             1,
                                             max_samples,
                                             {}});
        config = {{"tasks", tasks},
                  {"planners", names},
                  {"runs", ex.runs},
                  {"seed", ex.seed},
                  {"time", time_budget},
                  {"resolution", resolution},
                  {"ompl_range", tuning.range},
                  {"ompl_stddev", tuning.stddev},
                  {"max_samples", max_samples}};
        return all;
    };
    e.run = [&](const bench::job& j) {
        if (j.sampler.rfind("pcaprm_", 0) == 0) {
            bench::job ours = j;
            ours.sampler = j.sampler.substr(7);
            bench::record rec = bench::run_job(ours, false);
            rec.j.sampler = j.sampler;
            if (rec.time_s > time_budget) {
                rec.solved = false;
                rec.status = "timeout";
            }
            return rec;
        }
        for (const auto& p : theirs)
            if (p.name == j.sampler) return run_ompl(p, j, time_budget, resolution);
        throw std::invalid_argument("unknown planner " + j.sampler);
    };
    e.print = print_peer;
    e.ompl_planner = [](const bench::record& r) { return r.j.sampler; };
    return bench::run_experiment(e, ro);
}
