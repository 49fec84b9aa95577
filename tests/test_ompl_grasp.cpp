// RegionPRM behind OMPL's Planner interface with the flagship's wrist regions, IK lifts and strict
// profile: it solves both grasp tasks through OMPL, and every path passes pcaprm's strict re-check.
#include <doctest/doctest.h>

#include <memory>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <pcaprm/apps/grasp_profiles.hpp>
#include <pcaprm/apps/task_files.hpp>
#include <pcaprm/ompl/region_prm_planner.hpp>

namespace ob = ompl::base;

TEST_CASE("RegionPRM with the wrist regions solves t-object and yellow-can through OMPL") {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    using namespace pcaprm::apps;
    using planner_type =
        pcaprm::ompl_bridge::region_prm_planner<grasp_regions, pcaprm::pca_sampling<dimension>, dimension>;
    for (const auto* name : {"t-object", "yellow-can"}) {
        const auto scene = pcaprm::apps::load_task_scene(name);
        const auto& t = scene.task;
        const auto o = profile_options(grasp_profile::strict, scene, sampler_kind::pca);
        constexpr int runs = 5;
        int solved = 0;
        for (int run = 0; run < runs; ++run) {
            auto space = std::make_shared<ob::RealVectorStateSpace>(dimension);
            space->setBounds(0.0, 1.0);
            auto si = std::make_shared<ob::SpaceInformation>(space);
            auto checker = std::make_shared<pcaprm::apps::tx90_sah_checker>(
                pcaprm::apps::make_tx90_sah_checker(t));
            si->setStateValidityChecker([checker](const ob::State* s) {
                return checker->is_valid(pcaprm::ompl_bridge::to_vector<dimension>(s));
            });
            si->setStateValidityCheckingResolution(o.prm.resolution / space->getMaximumExtent());
            si->setup();
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::ScopedState<> start(space), goal(space);
            pcaprm::ompl_bridge::to_state(t.init, start.get());
            pcaprm::ompl_bridge::to_state(t.goal, goal.get());
            pdef->setStartAndGoalStates(start, goal);
            planner_type planner(si, make_grasp_regions(t, o),
                                 pcaprm::pca_sampling<dimension>(
                                     pcaprm::pca_box_options{o.half_width_sigmas, o.min_half_width},
                                     0, o.pca_window),
                                 o.prm);
            planner.setProblemDefinition(pdef);
            planner.setup();
            // The profile's 40,000 samples end a run; the clock is only a safety net.
            const auto status = planner.solve(ob::timedPlannerTerminationCondition(600.0));
            CAPTURE(name);
            CAPTURE(run);
            CAPTURE(planner.last_result().message);
            if (status != ob::PlannerStatus::EXACT_SOLUTION) continue;
            ++solved;
            const auto* p = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
            std::vector<configuration> path;
            for (std::size_t i = 0; i < p->getStateCount(); ++i)
                path.push_back(pcaprm::ompl_bridge::to_vector<dimension>(p->getState(i)));
            CHECK(path.front() == t.init);
            CHECK(path.back() == t.goal);
            CHECK(verify_path(t, self_collision::full, path, strict_verification_resolution).valid);
        }
        MESSAGE(std::string(name) << ": RegionPRM-wrist through OMPL solved " << solved << "/"
                                  << runs);
        CHECK(solved >= 4);
    }
}
