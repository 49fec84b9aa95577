// OMPL's planners and ours side by side on the TX90 + SAH tasks: the same 11-D control space
// ([0, 1]^11 as an ompl::base::RealVectorStateSpace), the same FCL checker (a fresh
// make_tx90_sah_checker per run as the StateValidityChecker), the same motion resolution
// (0.005 control units, as a fraction of the space's extent), the same time budget per run.
//
//   bench_ompl_peer --runs 10 --time 5 --json peer.json --ompl-log peer.log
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
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "bench_common.hpp"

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

// The FCL checker of the task behind OMPL's interface; counts calls.
class fcl_validity : public ob::StateValidityChecker {
public:
    fcl_validity(const ob::SpaceInformationPtr& si, const pcaprm::tasks::task& t)
        : ob::StateValidityChecker(si), checker_(pcaprm::robots::make_tx90_sah_checker(t)) {}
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
    mutable pcaprm::robots::tx90_sah_checker checker_;
    mutable std::size_t calls_ = 0;
};

struct ompl_planner {
    std::string name;
    std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)> make;
    std::function<ob::ValidStateSamplerPtr(const ob::SpaceInformation*)> sampler; // empty: default
};

std::vector<ompl_planner> ompl_planners() {
    const auto prm = [](const ob::SpaceInformationPtr& si) {
        return std::make_shared<og::PRM>(si);
    };
    return {
        {"ompl_prm_uniform", prm,
         [](const ob::SpaceInformation* si) {
             return std::make_shared<ob::UniformValidStateSampler>(si);
         }},
        {"ompl_prm_gaussian", prm,
         [](const ob::SpaceInformation* si) {
             return std::make_shared<ob::GaussianValidStateSampler>(si);
         }},
        {"ompl_prm_bridge", prm,
         [](const ob::SpaceInformation* si) {
             return std::make_shared<ob::BridgeTestValidStateSampler>(si);
         }},
        {"ompl_lazyprm",
         [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::LazyPRM>(si); },
         {}},
        {"ompl_rrtconnect",
         [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRTConnect>(si); },
         {}},
        {"ompl_bitrrt",
         [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::BiTRRT>(si); },
         {}},
        {"ompl_kpiece1",
         [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::KPIECE1>(si); },
         {}},
    };
}

bench::record run_ompl(const ompl_planner& p, const bench::job& j, double time_budget,
                       double resolution) {
    const auto task = *pcaprm::tasks::task_by_name(j.task);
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
    ss.setPlanner(p.make(si));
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

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"OMPL planners and pcaprm on the TX90 + SAH tasks, same checker and budget"};
    std::string tasks_arg = "t-object,yellow-can", ours_arg = "pca,gaussian,bridge,uniform",
                omplp_arg = "all", json, csv, ompl_log;
    std::size_t runs = 10, max_samples = 40000;
    std::uint64_t seed = 1;
    double time_budget = 5.0, resolution = 0.005;
    app.add_option("--tasks", tasks_arg, "Comma-separated tasks")->capture_default_str();
    app.add_option("--ours", ours_arg, "Our samplers (pcaprm region PRM)")->capture_default_str();
    app.add_option("--ompl", omplp_arg, "OMPL planners (names without ompl_, or all)")
        ->capture_default_str();
    app.add_option("--runs", runs, "Runs per task and planner")
        ->check(pcaprm::apps::count_in(1, 1'000'000))
        ->capture_default_str();
    app.add_option("--seed", seed, "Base seed")
        ->check(pcaprm::apps::count_in(0))
        ->capture_default_str();
    app.add_option("--time", time_budget, "Time budget per run [s]")
        ->check(pcaprm::apps::positive_number())
        ->capture_default_str();
    app.add_option("--max-samples", max_samples, "Our sample budget")
        ->check(pcaprm::apps::count_in(1, pcaprm::apps::max_of<std::size_t>()))
        ->capture_default_str();
    app.add_option("--resolution", resolution, "Motion resolution [control units]")
        ->check(pcaprm::apps::positive_number())
        ->capture_default_str();
    app.add_option("--json", json, "Per-run records as JSON");
    app.add_option("--csv", csv, "Per-run records as CSV");
    app.add_option("--ompl-log", ompl_log, "OMPL benchmark log (FILE.<task>.log if several)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        (void)app.exit(e);
        return 2; // bad arguments, as every program here
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    // OMPL seeds its generators once per process (setSeed after the first RNG is ignored), so
    // OMPL runs are reproducible as a sequence for a given --seed, not one by one.
    ompl::RNG::setSeed(static_cast<std::uint32_t>(bench::splitmix64(seed) & 0xffffffffu) | 1u);
    try {
        bench::check_outputs({csv, json, ompl_log});
        const auto tasks = bench::split(tasks_arg), ours = bench::split(ours_arg);
        std::vector<ompl_planner> theirs;
        for (auto& p : ompl_planners())
            if (omplp_arg == "all" || omplp_arg.find(p.name.substr(5)) != std::string::npos)
                theirs.push_back(p);
        std::vector<std::string> names;
        for (const auto& s : ours)
            names.push_back("pcaprm_" + s);
        for (const auto& p : theirs)
            names.push_back(p.name);
        const std::size_t total = runs * tasks.size() * names.size();
        std::vector<bench::record> records;
        const auto t0 = bench::clock_type::now();
        std::size_t index = 0;
        for (std::size_t r = 0; r < runs; ++r)
            for (const auto& t : tasks)
                for (const auto& n : names) {
                    bench::job j{index++, t, n,           "strict", r, bench::run_seed(seed, r),
                                 10,      1, max_samples, {}};
                    bench::record rec;
                    if (n.rfind("pcaprm_", 0) == 0) {
                        bench::job jj = j;
                        jj.sampler = n.substr(7);
                        rec = bench::run_job(jj, false);
                        rec.j.sampler = n;
                        if (rec.time_s > time_budget) {
                            rec.solved = false;
                            rec.status = "timeout";
                        }
                    } else {
                        for (const auto& p : theirs)
                            if (p.name == n) rec = run_ompl(p, j, time_budget, resolution);
                    }
                    records.push_back(rec);
                    const double el =
                        std::chrono::duration<double>(bench::clock_type::now() - t0).count();
                    std::fprintf(
                        stderr, "\r[ompl_peer] %zu/%zu runs, elapsed %s, ETA %s   ", records.size(),
                        total, bench::format_duration(el).c_str(),
                        bench::format_duration(el / records.size() * (total - records.size()))
                            .c_str());
                }
        std::fprintf(stderr, "\n");
        std::printf("%zu runs per cell, time budget %.1f s, resolution %.4g, our max %zu "
                    "samples\n",
                    runs, time_budget, resolution, max_samples);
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
                std::printf("%-20s %5.0f%% %10.3f %10.3f %12.0f %10.3f\n", n.c_str(),
                            100.0 * ok / static_cast<double>(all), bench::median(times),
                            bench::quantile(times, 0.9), bench::median(checks),
                            bench::median(lens));
            }
        }
        std::printf("(times of failed runs count as infinite in the median and p90)\n");
        nlohmann::json config = {{"experiment", "ompl_peer"},
                                 {"tasks", tasks},
                                 {"planners", names},
                                 {"runs", runs},
                                 {"seed", seed},
                                 {"time", time_budget},
                                 {"resolution", resolution},
                                 {"max_samples", max_samples}};
        if (!csv.empty()) bench::write_csv(csv, records);
        if (!json.empty()) bench::write_json(json, config, records);
        if (!ompl_log.empty())
            for (const auto& t : tasks) {
                std::vector<bench::record> rt;
                double tot = 0;
                for (const auto& r : records)
                    if (r.j.task == t) {
                        rt.push_back(r);
                        tot += r.time_s;
                    }
                bench::write_ompl_log(
                    bench::per_task_file(ompl_log, t, tasks.size() > 1), "pcaprm_ompl_peer_" + t,
                    config.dump(), seed, rt, [](const bench::record& r) { return r.j.sampler; },
                    tot);
            }
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
