// pcaprm's PCA sampler inside OMPL's planners, next to OMPL's own samplers: PRM (valid-state
// sampler) and RRTConnect (state sampler), on the 6-D oblique slot and on the T-object grasp
// (TX90 + SAH, 11-D, FCL), same seeds and the same time budget per run; and pcaprm's region PRM
// itself as an OMPL planner (pcaprm::ompl_bridge::RegionPRM, identity projection: it knows nothing of
// the wrist), picked like any other.
//
//   ompl_pca_sampler [--runs 10] [--time 2] [--tasks slot,t-object]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <pcaprm/apps/task_files.hpp>
#include <pcaprm/ompl/pca_sampler.hpp>
#include <pcaprm/ompl/region_prm_planner.hpp>
#include <pcaprm/apps/tx90_sah_checker.hpp>
#include <pcaprm/scenarios/oblique_slot.hpp>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

struct problem {
    std::string name;
    int dim;
    std::function<bool(const Eigen::VectorXd&)> valid; // called from one thread per run
    Eigen::VectorXd start, goal;
    double resolution; // motion-check step in configuration units
};

struct outcome {
    int solved = 0;
    std::vector<double> times;
};

outcome run(const problem& pb, const std::string& planner, bool pca, int runs, double budget) {
    outcome o;
    for (int r = 0; r < runs; ++r) {
        // --- the ~20 lines a user writes to put the PCA sampler into OMPL -----------------
        auto space = std::make_shared<ob::RealVectorStateSpace>(pb.dim);
        space->setBounds(0.0, 1.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(
            [&pb](const ob::State* s) { return pb.valid(pcaprm::ompl_bridge::to_eigen(s, pb.dim)); });
        si->setStateValidityCheckingResolution(pb.resolution / space->getMaximumExtent());
        std::shared_ptr<pcaprm::adaptive_pca_sampler<>> vs; // for RRTConnect's state sampler
        if (pca) {
            pcaprm::ompl_bridge::pca_sampler_options opt;
            opt.goal = pb.goal; // S starts as free samples near the goal
            si->setValidStateSamplerAllocator(pcaprm::ompl_bridge::pca_valid_state_sampler_allocator(opt));
            // RRT-style planners take unchecked targets: seed a V_S from the valid sampler.
            pcaprm::ompl_bridge::pca_valid_state_sampler seeded(si.get(), opt);
            vs = std::make_shared<pcaprm::adaptive_pca_sampler<>>(seeded.pca());
            space->setStateSamplerAllocator(pcaprm::ompl_bridge::pca_state_sampler_allocator(vs));
        }
        si->setup();
        // ----------------------------------------------------------------------------------
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<> start(space), goal(space);
        pcaprm::ompl_bridge::to_state(pb.start, start.get());
        pcaprm::ompl_bridge::to_state(pb.goal, goal.get());
        pdef->setStartAndGoalStates(start, goal);
        ob::PlannerPtr p;
        if (planner == "PRM")
            p = std::make_shared<og::PRM>(si);
        else if (planner == "RegionPRM")
            p = pcaprm::ompl_bridge::make_region_prm(si); // its own PCA sampling, no sampler set
        else
            p = std::make_shared<og::RRTConnect>(si);
        p->setProblemDefinition(pdef);
        p->setup();
        const auto t0 = std::chrono::steady_clock::now();
        const auto status = p->solve(budget);
        const double t =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (status == ob::PlannerStatus::EXACT_SOLUTION) {
            ++o.solved;
            o.times.push_back(t);
        }
    }
    return o;
}

[[nodiscard]] double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    int runs = 10;
    double budget = 2.0;
    std::string tasks = "slot,t-object";
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--runs"))
            runs = std::max(1, std::atoi(argv[i + 1]));
        else if (!std::strcmp(argv[i], "--time"))
            budget = std::max(0.01, std::atof(argv[i + 1]));
        else if (!std::strcmp(argv[i], "--tasks"))
            tasks = argv[i + 1];
        else {
            std::fprintf(stderr,
                         "usage: ompl_pca_sampler [--runs N] [--time S] [--tasks slot,t-object]\n");
            return 2;
        }
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(1); // the sequence of runs is reproducible up to OMPL's threads

    std::vector<problem> problems;
    if (tasks.find("slot") != std::string::npos) {
        auto world = std::make_shared<pcaprm::scenarios::oblique_slot<6>>(
            6, pcaprm::scenarios::oblique_slot<6>::options{.narrow_dims = 5});
        problems.push_back({"slot 6-D", 6,
                            [world](const Eigen::VectorXd& q) {
                                return world->is_valid(Eigen::Matrix<double, 6, 1>(q));
                            },
                            world->start(), world->goal(), 0.005});
    }
    if (tasks.find("t-object") != std::string::npos) {
        const auto t = pcaprm::apps::load_task("t-object");
        auto checker = std::make_shared<decltype(pcaprm::apps::make_tx90_sah_checker(
            t, pcaprm::robots::self_collision::full))>(
            pcaprm::apps::make_tx90_sah_checker(t, pcaprm::robots::self_collision::full));
        problems.push_back({"t-object 11-D", 11,
                            [checker](const Eigen::VectorXd& q) {
                                return checker->is_valid(
                                    pcaprm::robots::tx90_sah::configuration(q));
                            },
                            t.init, t.goal, 0.005});
    }
    std::printf("%-14s %-11s %-9s %8s %14s   (%d runs, %.1f s each)\n", "problem", "planner",
                "sampler", "solved", "median time", runs, budget);
    for (const auto& pb : problems)
        for (const std::string planner : {"PRM", "RRTConnect", "RegionPRM"})
            for (const bool pca : {false, true}) {
                if (planner == "RegionPRM" && !pca) continue;
                const auto o = run(pb, planner, planner == "RegionPRM" ? false : pca, runs, budget);
                std::printf("%-14s %-11s %-9s %5d/%-2d %12.3f s\n", pb.name.c_str(),
                            planner.c_str(), pca ? "pcaprm" : "uniform", o.solved, runs,
                            median(o.times));
                std::fflush(stdout);
            }
}
