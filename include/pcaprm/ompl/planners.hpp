#pragma once
// OMPL's planners by name, one list for every program that runs them beside pcaprm's (bench_mbm,
// bench_ompl_peer): OMPL's own choice of planners by name (as ompl::tools::SelfConfig and the
// Benchmark tool take them), with the one setting the comparisons tune, the range:
//
//   auto planner = make_planner("rrtconnect", si);          // OMPL's defaults
//   auto planner = make_planner("bitrrt", si, 0.05);        // range 0.05 (frontier half of it)
//
// An unknown name throws std::invalid_argument naming the known ones.
#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

namespace pcaprm::ompl_bridge {

inline constexpr std::array<std::string_view, 5> planner_names{"rrtconnect", "prm", "lazyprm",
                                                               "bitrrt", "kpiece1"};

// OMPL's planner `name` on si. range > 0 sets the planners' range (RRTConnect, LazyPRM, BiTRRT,
// KPIECE1; PRM has none): BiTRRT's frontier threshold then is half of it, since BiTRRT rejects
// every node closer than the threshold once they outnumber the frontier ones (with a range below
// the threshold it adds none). range 0: OMPL's defaults (a fraction of the space's extent).
[[nodiscard]] inline ::ompl::base::PlannerPtr
make_planner(std::string_view name, const ::ompl::base::SpaceInformationPtr& si,
             double range = 0.0) {
    namespace og = ::ompl::geometric;
    const auto ranged = [range](auto p) {
        if (range > 0) p->setRange(range);
        return p;
    };
    if (name == "rrtconnect") return ranged(std::make_shared<og::RRTConnect>(si));
    if (name == "prm") return std::make_shared<og::PRM>(si);
    if (name == "lazyprm") return ranged(std::make_shared<og::LazyPRM>(si));
    if (name == "kpiece1") return ranged(std::make_shared<og::KPIECE1>(si));
    if (name == "bitrrt") {
        auto p = ranged(std::make_shared<og::BiTRRT>(si));
        if (range > 0) p->setFrontierThreshold(0.5 * range);
        return p;
    }
    std::string known;
    for (const auto n : planner_names)
        known += (known.empty() ? "" : ", ") + std::string(n);
    throw std::invalid_argument("unknown OMPL planner '" + std::string(name) + "' (" + known + ")");
}

} // namespace pcaprm::ompl_bridge
