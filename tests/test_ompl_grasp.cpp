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

#include <ompl/base/DiscreteMotionValidator.h>
#include <pcaprm/apps/grasp_profiles.hpp>
#include <pcaprm/apps/task_files.hpp>
#include <pcaprm/ompl/batched_motion_validator.hpp>
#include <pcaprm/ompl/certified_motion_validator.hpp>
#include <pcaprm/ompl/region_prm_planner.hpp>
#include <pcaprm/planner/path_tools.hpp>

#include <random>

namespace ob = ompl::base;

namespace {

// A motion near a goal: its start within N(0, 0.004) of the goal per control, its end within
// N(0, step) of the start, both clamped to the unit cube.
std::pair<pcaprm::apps::configuration, pcaprm::apps::configuration>
motion_near(const pcaprm::apps::configuration& goal, std::mt19937_64& rng, double step) {
    std::normal_distribution<double> n01;
    pcaprm::apps::configuration qa = goal;
    for (auto& x : qa)
        x += 0.004 * n01(rng);
    qa = qa.cwiseMax(0.0).cwiseMin(1.0);
    pcaprm::apps::configuration qb = qa;
    for (auto& x : qb)
        x += step * n01(rng);
    return {qa, qb.cwiseMax(0.0).cwiseMin(1.0)};
}

// The t-object task's control space for OMPL, with the task's checker as its validity checker.
struct ompl_task_space {
    std::shared_ptr<ob::RealVectorStateSpace> space;
    std::shared_ptr<ob::SpaceInformation> si;
    std::shared_ptr<pcaprm::apps::tx90_sah_checker> checker;
};
ompl_task_space t_object_space(const pcaprm::tasks::task& t) {
    using namespace pcaprm::apps;
    auto space = std::make_shared<ob::RealVectorStateSpace>(dimension);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    auto checker = std::make_shared<tx90_sah_checker>(make_tx90_sah_checker(t));
    si->setStateValidityChecker([checker](const ob::State* s) {
        return checker->is_valid(pcaprm::ompl_bridge::to_vector<dimension>(s));
    });
    return {space, si, checker};
}

} // namespace

TEST_CASE("RegionPRM with the wrist regions solves t-object and yellow-can through OMPL") {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    using namespace pcaprm::apps;
    using planner_type =
        pcaprm::ompl_bridge::region_prm_planner<grasp_regions, pcaprm::pca_sampling<dimension>,
                                                dimension>;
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
            // The strict profile certifies a found path's edges: through OMPL, with pcaprm's
            // certifying MotionValidator.
            si->setMotionValidator(
                std::make_shared<
                    pcaprm::ompl_bridge::certified_motion_validator<pcaprm::robots::tx90_sah>>(
                    si, pcaprm::apps::make_tx90_sah_checker(t)));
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

TEST_CASE("certified_motion_validator: OMPL's checkMotion certifies, and reports the proved part") {
    // Edges near the t-object goal (low clearance): a certified edge is free when sampled at
    // 1e-5 controls; an edge that is not certified reports lastValid with [0, t] proved free,
    // its state valid; RegionPRM with motion_check certified refuses a plain validator.
    using namespace pcaprm::apps;
    const auto t = load_task("t-object");
    const auto [space, si, checker] = t_object_space(t);
    auto mv =
        std::make_shared<pcaprm::ompl_bridge::certified_motion_validator<pcaprm::robots::tx90_sah>>(
            si, make_tx90_sah_checker(t));
    si->setMotionValidator(mv);
    si->setup();
    const auto box = pcaprm::box_space<dimension>::unit_cube();
    std::mt19937_64 rng(5);
    ob::ScopedState<> a(space), b(space), last(space);
    int certified = 0, refused = 0;
    for (int it = 0; it < 4000 && (certified < 20 || refused < 10); ++it) {
        const auto [qa, qb] = motion_near(t.goal, rng, it % 4 ? 0.001 : 0.02);
        if (!checker->is_valid(qa)) continue;
        pcaprm::ompl_bridge::to_state(qa, a.get());
        pcaprm::ompl_bridge::to_state(qb, b.get());
        std::pair<ob::State*, double> lv{last.get(), -1.0};
        if (si->checkMotion(a.get(), b.get(), lv)) {
            ++certified;
            CHECK(pcaprm::verify_path(box, *checker, std::vector{qa, qb}, 1e-5).valid);
        } else {
            ++refused;
            CHECK(lv.second >= 0.0);
            CHECK(lv.second < 1.0);
            CHECK(checker->is_valid(pcaprm::ompl_bridge::to_vector<dimension>(last.get())));
            const configuration qv = qa + lv.second * (qb - qa);
            CHECK(pcaprm::verify_path(box, *checker, std::vector{qa, qv}, 1e-5).valid);
        }
    }
    CHECK(certified >= 20);
    CHECK(refused >= 10);
    CHECK(mv->getValidMotionCount() == static_cast<unsigned>(certified));
    CHECK(mv->getInvalidMotionCount() == static_cast<unsigned>(refused));

    // RegionPRM, motion_check certified, OMPL's default validator: refused, not run uncertified.
    auto si2 = std::make_shared<ob::SpaceInformation>(space);
    si2->setStateValidityChecker([checker](const ob::State* s) {
        return checker->is_valid(pcaprm::ompl_bridge::to_vector<dimension>(s));
    });
    si2->setup();
    auto p = pcaprm::ompl_bridge::ompl_region_prm_parameters();
    p.motion_check = pcaprm::motion_checking::certified;
    pcaprm::ompl_bridge::region_prm_planner<> planner(si2, pcaprm::ball_regions<Eigen::VectorXd>(),
                                                      pcaprm::pca_sampling<>(), p);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si2);
    ob::ScopedState<> s0(space), s1(space);
    pcaprm::ompl_bridge::to_state(t.init, s0.get());
    pcaprm::ompl_bridge::to_state(t.goal, s1.get());
    pdef->setStartAndGoalStates(s0, s1);
    planner.setProblemDefinition(pdef);
    planner.setup();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    CHECK(planner.solve(ob::timedPlannerTerminationCondition(5.0)) == ob::PlannerStatus::ABORT);
}

TEST_CASE("batched_motion_validator: OMPL's DiscreteMotionValidator's verdicts and lastValid, "
          "batches of 4 through the lanes tier") {
    // Motions near the t-object goal (low clearance, many invalid), the TX90 + SAH checker with
    // its lanes tier forced on (off by default for a robot of primitives): checkMotion and
    // checkMotion with lastValid agree with OMPL's validator on the same scalar checker.
    using namespace pcaprm::apps;
    const auto t = load_task("t-object");
    const auto [space, si, checker] = t_object_space(t);
    si->setStateValidityCheckingResolution(0.002);
    si->setup();
    auto lanes_checker = make_tx90_sah_checker(t);
    lanes_checker.set_lanes_tier(true);
    pcaprm::ompl_bridge::batched_motion_validator<tx90_sah_checker, configuration> batched(
        si, lanes_checker);
    ob::DiscreteMotionValidator reference(si);
    std::mt19937_64 rng(8);
    ob::ScopedState<> a(space), b(space), l1(space), l2(space);
    int valid = 0, invalid = 0, disagree = 0;
    for (int it = 0; it < 20000 && (valid < 40 || invalid < 40); ++it) {
        const auto [qa, qb] = motion_near(t.goal, rng, it % 2 ? 0.001 : 0.02);
        if (!checker->is_valid(qa)) continue;
        pcaprm::ompl_bridge::to_state(qa, a.get());
        pcaprm::ompl_bridge::to_state(qb, b.get());
        const bool x = batched.checkMotion(a.get(), b.get());
        const bool y = reference.checkMotion(a.get(), b.get());
        disagree += x != y;
        (y ? valid : invalid) += 1;
        std::pair<ob::State*, double> v1{l1.get(), -1.0}, v2{l2.get(), -1.0};
        const bool x2 = batched.checkMotion(a.get(), b.get(), v1);
        const bool y2 = reference.checkMotion(a.get(), b.get(), v2);
        disagree += x2 != y2 || x2 != y;
        if (!y2) {
            CHECK(v1.second == doctest::Approx(v2.second).epsilon(1e-12));
            CHECK(space->distance(l1.get(), l2.get()) < 1e-12);
        }
    }
    MESSAGE(valid << " valid and " << invalid << " invalid motions; " << batched.checks()
                  << " configurations checked in batches");
    CHECK(disagree == 0);
    CHECK(valid >= 20);
    CHECK(invalid >= 20);
}
