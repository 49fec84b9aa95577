// The PCA sampler inside OMPL 1.5: adapters return only valid states, and the sampler raises
// OMPL PRM's success on the 6-D oblique slot at a fixed budget of collision checks.
#include <doctest/doctest.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <pcaprm/ompl/pca_sampler.hpp>
#include <pcaprm/ompl/region_prm_planner.hpp>
#include <pcaprm/scenarios/oblique_slot.hpp>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {
// OMPL seeds its generators once per process, before the first one is made: our planners draw
// from engines seeded by ompl::RNG, so this makes RegionPRM's runs repeat (OMPL's PRM checks
// solutions in a second thread and does not repeat exactly).
const std::uint32_t seed = [] {
    const char* s = std::getenv("PCAPRM_OMPL_SEED");
    const auto v = static_cast<std::uint32_t>(s ? std::strtoul(s, nullptr, 10) : 1);
    ompl::RNG::setSeed(v);
    return v;
}();
constexpr int D = 6;
struct slot_problem {
    pcaprm::scenarios::oblique_slot<D> world{D, {.narrow_dims = D - 1}};
    std::shared_ptr<ob::RealVectorStateSpace> space = std::make_shared<ob::RealVectorStateSpace>(D);
    ob::SpaceInformationPtr si;
    std::shared_ptr<std::atomic<std::size_t>> checks =
        std::make_shared<std::atomic<std::size_t>>(0);
    slot_problem() {
        space->setBounds(0.0, 1.0);
        si = std::make_shared<ob::SpaceInformation>(space);
        auto w = world;
        auto c = checks;
        si->setStateValidityChecker([w, c](const ob::State* s) {
            ++*c;
            return w.is_valid(pcaprm::ompl_bridge::to_eigen(s, D));
        });
        si->setStateValidityCheckingResolution(0.005 / std::sqrt(double(D))); // of the extent
        si->setup();
    }
};
} // namespace

TEST_CASE("OMPL adapters: conversions, bounds, and only valid states from the PCA sampler") {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    slot_problem p;
    const auto box = pcaprm::ompl_bridge::make_box_space(p.space->getBounds());
    CHECK(box.dim() == D);
    pcaprm::ompl_bridge::pca_sampler_options opt;
    opt.goal = p.world.goal();
    pcaprm::ompl_bridge::pca_valid_state_sampler vss(p.si.get(), opt);
    CHECK(vss.pca().ready());
    ob::ScopedState<> s(p.space);
    int got = 0;
    for (int i = 0; i < 300; ++i)
        if (vss.sample(s.get())) {
            ++got;
            CHECK(p.world.is_valid(pcaprm::ompl_bridge::to_eigen(s.get(), D)));
            CHECK(p.space->satisfiesBounds(s.get()));
        }
    CHECK(got == 300);
    CHECK(vss.pca().set_size() > static_cast<std::size_t>(2 * D)); // samples joined S
    // The unchecked sampler draws inside the bounds, from a V_S it is given.
    auto vs = std::make_shared<pcaprm::adaptive_pca_sampler<>>(D);
    for (int i = 0; i <= D; ++i) {
        Eigen::VectorXd q = p.world.goal();
        q[i % D] += 0.001 * (i + 1);
        vs->add(q);
    }
    pcaprm::ompl_bridge::pca_state_sampler ss(p.space.get(), vs, 1.0);
    for (int i = 0; i < 100; ++i) {
        ss.sampleUniform(s.get());
        CHECK(p.space->satisfiesBounds(s.get()));
        CHECK(vs->box().contains(pcaprm::ompl_bridge::to_eigen(s.get(), D)));
    }
    // Bad options name the problem.
    opt.goal = Eigen::VectorXd::Zero(3);
    CHECK_THROWS_WITH_AS(pcaprm::ompl_bridge::pca_valid_state_sampler(p.si.get(), opt),
                         doctest::Contains("goal has dimension 3"), pcaprm::error);
}

// OMPL's PRM checks solutions in a second thread, so runs are not bit-reproducible: the
// thresholds leave room (measured: uniform 0/8, PCA 4-7/8 over repeated runs of 8).
TEST_CASE("OMPL's PRM on the 6-D slot: the PCA sampler raises success at a fixed check budget") {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    constexpr int runs = 20;
    constexpr std::size_t budget = 1000000; // collision checks per run (samples and edges)
    int solved_uniform = 0, solved_pca = 0;
    for (int pca = 0; pca < 2; ++pca)
        for (int run = 0; run < runs; ++run) {
            slot_problem p;
            if (pca) {
                pcaprm::ompl_bridge::pca_sampler_options opt;
                opt.goal = p.world.goal();
                p.si->setValidStateSamplerAllocator(
                    pcaprm::ompl_bridge::pca_valid_state_sampler_allocator(opt));
            }
            auto pdef = std::make_shared<ob::ProblemDefinition>(p.si);
            ob::ScopedState<> start(p.space), goal(p.space);
            pcaprm::ompl_bridge::to_state(p.world.start(), start.get());
            pcaprm::ompl_bridge::to_state(p.world.goal(), goal.get());
            pdef->setStartAndGoalStates(start, goal);
            og::PRM prm(p.si);
            prm.setProblemDefinition(pdef);
            prm.setup();
            const auto checks = p.checks;
            checks->store(0);
            const auto status = prm.solve(
                ob::PlannerTerminationCondition([checks, budget] { return *checks >= budget; }));
            const bool ok = status == ob::PlannerStatus::EXACT_SOLUTION;
            (pca ? solved_pca : solved_uniform) += ok;
        }
    MESSAGE("OMPL PRM, 6-D slot, " << runs << " runs, " << budget << " checks: uniform "
                                   << solved_uniform << ", PCA " << solved_pca);
    CHECK(solved_pca >= 7);
    CHECK(solved_pca >= solved_uniform + 5);
}

namespace {
std::shared_ptr<ob::ProblemDefinition> slot_query(const slot_problem& p) {
    auto pdef = std::make_shared<ob::ProblemDefinition>(p.si);
    ob::ScopedState<> start(p.space), goal(p.space);
    pcaprm::ompl_bridge::to_state(p.world.start(), start.get());
    pcaprm::ompl_bridge::to_state(p.world.goal(), goal.get());
    pdef->setStartAndGoalStates(start, goal);
    return pdef;
}
} // namespace

TEST_CASE("RegionPRM as an ompl::base::Planner: solves the 6-D slot, exports its roadmap") {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    constexpr int runs = 20;
    int solved = 0;
    for (int run = 0; run < runs; ++run) {
        slot_problem p;
        auto planner = pcaprm::ompl_bridge::make_region_prm(p.si);
        CHECK(planner->getName() == "RegionPRM");
        planner->parameters().max_samples = 20000; // the budget ends a run, not the clock
        const auto pdef = slot_query(p);
        planner->setProblemDefinition(pdef);
        planner->setup();
        const auto status = planner->solve(ob::timedPlannerTerminationCondition(600.0));
        const auto& r = planner->last_result();
        CAPTURE(run);
        CAPTURE(r.message);
        // The exported roadmap is the query's: every node, both directions of every edge,
        // the start and the goal tagged.
        ob::PlannerData data(p.si);
        planner->getPlannerData(data);
        CHECK(data.numVertices() == r.nodes);
        CHECK(data.numEdges() == 2 * r.edges);
        CHECK(data.numStartVertices() == 1);
        CHECK(data.numGoalVertices() == 1);
        if (status != ob::PlannerStatus::EXACT_SOLUTION) {
            CHECK(r.status == pcaprm::plan_status::budget_exhausted);
            continue;
        }
        ++solved;
        // The solution OMPL holds is valid under OMPL's own checks and joins start to goal.
        const auto* path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
        REQUIRE(path->getStateCount() >= 2);
        CHECK(path->check());
        for (std::size_t i = 0; i + 1 < path->getStateCount(); ++i)
            CHECK(p.si->checkMotion(path->getState(i), path->getState(i + 1)));
        CHECK((pcaprm::ompl_bridge::to_eigen(path->getState(0), D) - p.world.start()).norm() ==
              0.0);
        CHECK((pcaprm::ompl_bridge::to_eigen(path->getState(path->getStateCount() - 1), D) -
               p.world.goal())
                  .norm() == 0.0);
    }
    MESSAGE("RegionPRM through OMPL, 6-D slot, 20,000 samples, OMPL seed " << seed << ": " << solved
                                                                           << "/" << runs);
    CHECK(solved >= 15); // measured 17-20 of 20 over OMPL seeds 1-8
}

TEST_CASE("RegionPRM: the termination condition stops it; parameters; wrong spaces refused") {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    slot_problem p;
    auto planner = pcaprm::ompl_bridge::make_region_prm(p.si);
    planner->setProblemDefinition(slot_query(p));
    planner->setup();
    CHECK(planner->solve(ob::plannerAlwaysTerminatingCondition()) == ob::PlannerStatus::TIMEOUT);
    CHECK(planner->last_result().status == pcaprm::plan_status::stopped);
    CHECK(planner->last_result().samples == 0);
    // The resolution is OMPL's, in the space's units.
    CHECK(
        planner->parameters().resolution ==
        doctest::Approx(p.si->getStateValidityCheckingResolution() * p.space->getMaximumExtent()));
    // OMPL's parameter interface: a valid value is taken, an invalid one is refused by name.
    CHECK(planner->params().setParam("k_vs", "5"));
    CHECK(planner->parameters().k_vs == 5);
    const double delta_r = planner->parameters().delta_r;
    (void)planner->params().setParam("delta_r", "-1");
    CHECK(planner->parameters().delta_r == delta_r);
    // A fixed-size planner on a space of another size.
    CHECK_THROWS_WITH_AS(
        (pcaprm::ompl_bridge::region_prm_planner<pcaprm::ball_regions<Eigen::Vector3d>,
                                                 pcaprm::pca_sampling<3>, 3>(p.si)),
        doctest::Contains("OMPL bounds have dimension 6, expected 3"), pcaprm::error);
    // Only real-vector spaces.
    auto so2 = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::SO2StateSpace>());
    CHECK_THROWS_WITH_AS(pcaprm::ompl_bridge::make_region_prm(so2),
                         doctest::Contains("RealVectorStateSpace"), pcaprm::error);
}

TEST_CASE("RegionPRM: an OMPL parameter for every registry key of region_prm_parameters") {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    slot_problem p;
    auto planner = pcaprm::ompl_bridge::make_region_prm(p.si);
    std::vector<std::string> declared;
    planner->params().getParamNames(declared);
    std::set<std::string> expected;
    pcaprm::for_each_setting<pcaprm::region_prm_options>(
        pcaprm::planner_settings, [&](const auto& e) {
            if (e.info.key != "resolution") expected.insert(std::string(e.info.key)); // OMPL's own
        });
    CHECK(std::set<std::string>(declared.begin(), declared.end()) == expected);
    CHECK(expected.size() == 20);
    // The registry's parsing and words: 1e1 is an integer, 1.5 is not; the old value stays.
    CHECK(planner->params().setParam("k_vs", "1e1"));
    CHECK(planner->parameters().k_vs == 10);
    CHECK_FALSE(planner->params().setParam("k_vs", "1.5"));
    CHECK(planner->parameters().k_vs == 10);
    CHECK(planner->params().setParam("neighbours", "33"));
    CHECK(planner->parameters().roadmap.neighbors == 33);
    CHECK(planner->params().setParam("restart", "goal_region"));
    CHECK(planner->parameters().restart == pcaprm::delta_m_restart::goal_region);
    CHECK_FALSE(planner->params().setParam("restart", "sometimes"));
    CHECK(planner->params().setParam("count_free_vs", "true"));
    CHECK(planner->parameters().count_free_vs);
    CHECK(planner->params().setParam("edges", "screened")); // issue 18: OMPL's users get it too
    CHECK(planner->parameters().edges == pcaprm::edge_evaluation::screened);
    CHECK_FALSE(planner->params().setParam("lazy_screen", "0.5"));
    // validate() too: k_VS and k_MS not both 0.
    CHECK(planner->params().setParam("k_ms", "0"));
    CHECK_FALSE(planner->params().setParam("k_vs", "0"));
    CHECK(planner->parameters().k_vs == 10);
    // Values read back as the registry writes them, with OMPL's range hints.
    std::map<std::string, std::string> values;
    planner->params().getParams(values);
    CHECK(values["k_vs"] == "10");
    CHECK(values["delta_r"] == "0.15");
    CHECK(values["restart"] == "goal_region");
    CHECK(planner->params().getParam("k_vs")->getRangeSuggestion() == "0:1000000");
    CHECK(planner->params().getParam("restart")->getRangeSuggestion() ==
          "query_distance,goal_region");
    CHECK(planner->params().getParam("goal_bias")->getRangeSuggestion() == "0.0:1.0");
}
