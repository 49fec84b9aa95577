#pragma once
// pcaprm's region PRM (Algorithms 2 and 3 with a strategy in the V_S slot) as an
// ompl::base::Planner named "RegionPRM", so that OMPL users, and everything that picks planners
// through OMPL (SimpleSetup, Benchmark, MoveIt's OMPL interface), can select it like PRM.
//
//   auto planner = pcaprm::ompl_bridge::make_region_prm(si);                // identity projection
//   auto planner = pcaprm::ompl_bridge::make_region_prm(si, my_regions);    // wrist projection +
//   lifts ss.setPlanner(planner); ss.solve(10.0);
//
// The regions I_S, R_S, M_S are a pcaprm::region_family over Eigen::VectorXd (the projection
// pos(c) and its lifts; ball_regions<Eigen::VectorXd> is the identity). The strategy defaults to
// pca_sampling<>. Each solve() is one query from the first start to a goal state (the GoalState,
// or a state sampled from a GoalSampleableRegion); it ends at the first solution, when the
// termination condition fires (polled before every draw), or at parameters().max_samples
// (default here: no sample budget, the termination condition decides). getPlannerData() exports
// the last query's roadmap, start and goal tagged. The PRM's draws come from an engine seeded from
// ompl::RNG, so ompl::RNG::setSeed makes runs repeat. Its OMPL parameters (params()) are the
// settings registry's keys of region_prm_parameters (planner/settings.hpp, docs/settings.md), but
// resolution, which is OMPL's: setParam("neighbours", "20"), as `--set neighbours=20`.
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "../planner/goal_sampling.hpp"
#include "../planner/parameters.hpp"
#include "../planner/region_family.hpp"
#include "../planner/region_prm.hpp"
#include "../planner/result.hpp"
#include "../planner/settings.hpp"
#include "pca_sampler.hpp"

namespace pcaprm::ompl_bridge {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;

// A line of OMPL's log, naming the planner.
inline void ompl_log(::ompl::msg::LogLevel level, const std::string& planner,
                     const std::string& what) {
    ::ompl::msg::log(__FILE__, __LINE__, level, "%s: %s", planner.c_str(), what.c_str());
}

// The defaults of an OMPL-driven region PRM: the paper's, except that the termination condition,
// not a sample count, ends a query.
[[nodiscard]] inline region_prm_parameters ompl_region_prm_parameters() {
    region_prm_parameters p;
    p.max_samples = std::numeric_limits<std::size_t>::max();
    return p;
}

// Dim: the configuration size the regions and the strategy work on (Eigen::Dynamic, or the state
// space's dimension for fixed-size configurations such as tx90_sah::configuration).
template <class Regions = ball_regions<Eigen::VectorXd>, class Strategy = pca_sampling<>,
          int Dim = Eigen::Dynamic>
requires region_family<Regions, Eigen::Matrix<double, Dim, 1>>
class region_prm_planner : public ob::Planner {
public:
    using configuration = Eigen::Matrix<double, Dim, 1>;
    using planner_type = region_prm<box_space<Dim>, space_information_checker, Regions, Strategy>;

    region_prm_planner(const ob::SpaceInformationPtr& si, Regions regions = Regions(),
                       Strategy strategy = Strategy(),
                       region_prm_parameters params = ompl_region_prm_parameters(),
                       const std::string& name = "RegionPRM")
        : ob::Planner(si, name), regions_(std::move(regions)), strategy_(std::move(strategy)),
          settings_(params) {
        (void)box_space_of<Dim>(*si->getStateSpace()); // refuses other spaces and sizes, by name
        settings_.validate();
        specs_.approximateSolutions = false;
        specs_.multithreaded = false;
        specs_.directed = false;
        // The motion resolution is OMPL's (a fraction of the space's extent), in control units.
        settings_.resolution =
            si->getStateValidityCheckingResolution() * si->getStateSpace()->getMaximumExtent();
        declare_parameters();
    }

    // The parameters of the next solve() (validated there).
    [[nodiscard]] region_prm_parameters& parameters() noexcept { return settings_; }
    // The counters of the last query (samples, nodes, checks, status and message).
    [[nodiscard]] const plan_result<configuration>& last_result() const noexcept { return last_; }

    void setup() override {
        Planner::setup();
        settings_.resolution =
            si_->getStateValidityCheckingResolution() * si_->getStateSpace()->getMaximumExtent();
    }

    ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
        checkValidity();
        const ob::State* start = pis_.nextStart();
        if (start == nullptr) {
            ompl_log(::ompl::msg::LOG_ERROR, getName(), "no valid start state");
            return ob::PlannerStatus::INVALID_START;
        }
        const ob::State* goal_state = pis_.nextGoal(ptc);
        if (goal_state == nullptr) {
            ompl_log(::ompl::msg::LOG_ERROR, getName(), "no valid goal state");
            return ob::PlannerStatus::INVALID_GOAL;
        }
        const std::size_t dim = si_->getStateDimension();
        const configuration init = to_eigen(start, dim), goal = to_eigen(goal_state, dim);
        space_ = box_space_of<Dim>(*si_->getStateSpace());
        space_information_checker checker(si_.get());
        if (settings_.motion_check == motion_checking::certified && !checker.certifies()) {
            ompl_log(::ompl::msg::LOG_ERROR, getName(),
                     "motion_check certified: the SpaceInformation's MotionValidator is not a "
                     "certifying one (set pcaprm::ompl_bridge::certified_motion_validator, or "
                     "motion_check=sampled)");
            return ob::PlannerStatus::ABORT;
        }
        std::mt19937_64 engine = engine_from_ompl();
        try {
            planner_type prm(*space_, checker, regions_, strategy_, settings_);
            last_ = prm.solve(
                init, goal, engine, [&ptc] { return static_cast<bool>(ptc()); },
                [this](const auto& roadmap) { keep(roadmap); });
        } catch (const error& e) {
            ompl_log(::ompl::msg::LOG_ERROR, getName(), e.what());
            return ob::PlannerStatus::ABORT;
        }
        switch (last_.status) {
        case plan_status::solved: {
            auto path = std::make_shared<og::PathGeometric>(si_);
            ob::State* s = si_->allocState();
            for (const auto& q : last_.path) {
                to_state(q, s);
                path->append(s);
            }
            si_->freeState(s);
            pdef_->addSolutionPath(path, false, 0.0, getName());
            return ob::PlannerStatus::EXACT_SOLUTION;
        }
        case plan_status::invalid_start:
            return ob::PlannerStatus::INVALID_START;
        case plan_status::invalid_goal:
            return ob::PlannerStatus::INVALID_GOAL;
        case plan_status::stopped:
        case plan_status::budget_exhausted:
        case plan_status::sampling_stalled:
            break;
        }
        ompl_log(::ompl::msg::LOG_INFO, getName(), last_.message);
        return ob::PlannerStatus::TIMEOUT;
    }

    void clear() override {
        Planner::clear();
        free_states();
        last_ = {};
    }

    // The last query's roadmap: every vertex, every edge (weight: its length in the space's
    // metric); the start tagged as start vertex, the goal as goal vertex. The states are the
    // planner's (valid until the next solve() or clear()), as OMPL's own planners do.
    void getPlannerData(ob::PlannerData& data) const override {
        Planner::getPlannerData(data);
        for (std::size_t i = 0; i < states_.size(); ++i) {
            const ob::PlannerDataVertex v(states_[i], static_cast<int>(i));
            if (i == 0)
                data.addStartVertex(v);
            else if (i == 1)
                data.addGoalVertex(v);
            else
                data.addVertex(v);
        }
        for (const auto& [u, v] : edges_) {
            const ob::Cost w(si_->distance(states_[u], states_[v]));
            data.addEdge(ob::PlannerDataVertex(states_[u]), ob::PlannerDataVertex(states_[v]),
                         ob::PlannerDataEdge(), w);
            data.addEdge(ob::PlannerDataVertex(states_[v]), ob::PlannerDataVertex(states_[u]),
                         ob::PlannerDataEdge(), w);
        }
    }

    ~region_prm_planner() override { free_states(); }
    region_prm_planner(const region_prm_planner&) = delete; // owns OMPL states
    region_prm_planner& operator=(const region_prm_planner&) = delete;

private:
    // One OMPL parameter per registry key of region_prm_parameters (planner/settings.hpp), as text
    // parsed by the registry: setParam("k_vs", "1e1") sets 10, as --set k_vs=1e1 does. A value
    // refused by the registry or by validate() keeps the old one; setParam returns false and
    // OMPL warns with the reason. `resolution` is not one: it is OMPL's state validity checking
    // resolution times the space's extent (setup()).
    void declare_parameters() {
        pcaprm::for_each_setting<region_prm_options>(planner_settings, [this](const auto& e) {
            if (e.info.key == "resolution") return;
            const std::string key(e.info.key);
            ob::Planner::params().template declareParam<std::string>(
                key,
                [this, &e](const std::string& text) {
                    pcaprm::region_prm_options o{settings_};
                    pcaprm::write_setting(e, o,
                                          pcaprm::parse_setting_value(e.info, e.info.key, text));
                    o.prm.validate(); // throws pcaprm::error, a std::invalid_argument for OMPL
                    settings_ = o.prm;
                },
                [this, &e] {
                    return pcaprm::format_setting(e, pcaprm::region_prm_options{settings_});
                });
            ob::Planner::params().getParam(key)->setRangeSuggestion(range_suggestion(e.info));
        });
    }

    // OMPL's range hint: "0,1" for booleans, the names for named values, "lo:hi" for bounded
    // numbers (reals with a decimal point), nothing for unbounded ones.
    [[nodiscard]] static std::string range_suggestion(const pcaprm::setting_info& s) {
        switch (s.type) {
        case pcaprm::setting_type::boolean:
            return "0,1";
        case pcaprm::setting_type::named: {
            std::string out;
            for (const auto n : s.names) {    // appended, not "," + string: GCC 12's -Wrestrict
                if (!out.empty()) out += ','; // misfires on operator+(const char*, string&&)
                out += n;
            }
            return out;
        }
        case pcaprm::setting_type::integer:
            return pcaprm::setting_value_text(s, s.range.lo) + ":" +
                   pcaprm::setting_value_text(s, s.range.hi);
        case pcaprm::setting_type::number:
            break;
        }
        if (!std::isfinite(s.range.lo) || !std::isfinite(s.range.hi)) return {};
        const auto real = [](double x) {
            std::string t = pcaprm::settings_detail::shortest(x);
            return t.find_first_of(".e") == std::string::npos ? t + ".0" : t;
        };
        return real(s.range.lo) + ":" + real(s.range.hi);
    }

    template <class Roadmap>
    void keep(const Roadmap& r) {
        free_states();
        states_.reserve(r.num_vertices());
        for (std::size_t i = 0; i < r.num_vertices(); ++i) {
            states_.push_back(si_->allocState());
            to_state(r[i], states_.back());
        }
        const auto& g = r.graph();
        for (auto [e, end] = boost::edges(g); e != end; ++e)
            edges_.emplace_back(boost::source(*e, g), boost::target(*e, g));
    }

    void free_states() noexcept {
        for (ob::State* s : states_)
            si_->freeState(s);
        states_.clear();
        edges_.clear();
    }

    Regions regions_;
    Strategy strategy_;
    region_prm_parameters settings_;
    std::optional<box_space<Dim>> space_; // the planner keeps a pointer to it during a query
    plan_result<configuration> last_;
    std::vector<ob::State*> states_; // the last roadmap's vertices, owned
    std::vector<std::pair<std::size_t, std::size_t>> edges_;
};

// A RegionPRM over `regions` (identity projection by default) with the PCA strategy.
template <class Regions = ball_regions<Eigen::VectorXd>>
[[nodiscard]] std::shared_ptr<region_prm_planner<Regions>>
make_region_prm(const ob::SpaceInformationPtr& si, Regions regions = Regions()) {
    return std::make_shared<region_prm_planner<Regions>>(si, std::move(regions));
}

} // namespace pcaprm::ompl_bridge
