// bench_mbm: the MotionBenchMaker problems (docs/mbm.md), pcaprm's region PRM and OMPL 1.5's
// planners side by side on the same checker (the FCL checker of the URDF robot, a fresh copy per
// run), the same motion resolution and the same time budget per run.
//
//   bench_mbm                                   the 21 shipped problems (data/mbm/panda), all
//   planners bench_mbm --problems problems.tar.bz2 --planners pca-joint,ompl-rrtconnect --threads 2
//             --json mbm.json --csv mbm.csv --ompl-log mbm.log   (one line)
//   bench_mbm --problems /tmp/mbm-all --shard 0/2 --json a.json   (then --merge a.json b.json)
//
// --problems: a folder of pcaprm scene files (the converter's output, data/tools/mbm_to_scene.py),
// or what the converter reads (VAMP's problems.tar.bz2, a folder of <class>_<robot> folders, one
// such folder), converted into a temporary folder first (python3 + python3-yaml; --robot-dir
// names another robot than the Panda).
//
// Planners (--planners, comma-separated, or all):
//   <strategy>-<regions>  pcaprm's region PRM: strategy pca, gaussian, bridge or growth-region in
//                         the V_S slot, regions in joint space or on the tip position
//                         (docs/robots.md); the scene's settings, then --set. It certifies a
//                         found path's edges (motion_check certified, the URDF robots' default)
//                         before returning it (and searches on when an edge fails), so its
//                         paths pass the check
//   <strategy>-<regions>-sampled  the same with motion_check sampled: a found path's edges
//                         re-checked at resolution / 10 instead of certified (as before issue 26)
//   <strategy>-<regions>-lean  the same with verify_factor 1: edges checked at the planning
//                         resolution only, as OMPL's planners do (a path that then fails the
//                         re-check is a failed run, as theirs)
//   ompl-rrtconnect, ompl-prm, ompl-lazyprm, ompl-bitrrt, ompl-kpiece1: OMPL's, default
//                         parameters
//   ompl-rrtconnect-certified  RRTConnect whose edges are certified (pcaprm's
//                         certified_motion_validator) instead of sampled at --resolution
//   <strategy>-<regions>-nospheres, ompl-rrtconnect-nospheres  the same planners on the checker
//                         without its sphere tier (covering_spheres.hpp) nor its lanes tier: the
//                         "before" of issue 27
//   <strategy>-<regions>-nolanes, ompl-rrtconnect-nolanes  the same planners with the sphere tier
//                         but motions checked one configuration at a time (is_valid; for OMPL
//                         its DiscreteMotionValidator) instead of in batches of 4 through the
//                         lanes tier (sphere_batch.hpp; for OMPL pcaprm's
//                         batched_motion_validator, the default of every OMPL planner here but
//                         -certified)
//   ompl-rrtconnect-pca   RRTConnect drawing half its targets from pcaprm's V_S (seeded near
//                         the goal: pcaprm::ompl_bridge::pca_state_sampler)
//
// Every returned path is checked (every waypoint; every segment certified, or with
// --verification sampled at --verify-resolution; every
// self pair) and counted as solved only if it passes; then shortcut (--smooth tries at the
// planning resolution) and re-checked again: path_length is the shortcut path's when that passes,
// else the raw path's. A problem that cannot be loaded, or whose start or goal is in collision,
// is a record (status "refused", the reason in "reason"), counted in every table.
//
// Determinism: pcaprm's runs depend only on their job (seed = f(--seed, problem, run)); OMPL
// seeds its generators once per process, so OMPL's runs are reproducible as a sequence for one
// --seed, --threads 1 and one shard.
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <pcaprm/apps/grasp_cli.hpp>
#include <pcaprm/apps/narrowing.hpp>
#include <pcaprm/apps/robot_planning.hpp>
#include <pcaprm/apps/scene_file.hpp>
#include <pcaprm/apps/settings.hpp>
#include <pcaprm/ompl/batched_motion_validator.hpp>
#include <pcaprm/ompl/certified_motion_validator.hpp>
#include <pcaprm/ompl/pca_sampler.hpp>
#include <pcaprm/ompl/planners.hpp>

#include "bench_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>

extern char** environ;

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace fs = std::filesystem;

namespace bench {

// ---------------------------------------------------------------------------------------------
// Jobs and records

struct mbm_job {
    std::size_t index = 0; // position in the full (unsharded) job list
    std::string task;      // the problem's class ("cage"): one experiment of the OMPL log each
    std::string problem;   // "cage-0001"
    int number = 0;        // 1
    std::string file;      // the scene file
    std::string sampler;   // the planner ("pca-joint", "ompl-rrtconnect")
    std::size_t run = 0;
    std::uint64_t seed = 0;
    double clearance_mm = 0.0; // --clearances: the goal's clearance the problem is narrowed to
                               // (apps/narrowing.hpp); 0: the problem as written
};

struct mbm_record {
    mbm_job j;
    bool solved = false;   // a path was returned and passed the re-check
    bool verified = false; // the returned path passed the re-check
    std::string status, reason;
    std::size_t samples = 0, nodes = 0, edges = 0, motion_checks = 0, collision_checks = 0,
                path_waypoints = 0, verify_checks = 0, shortcuts = 0, verify_queries = 0;
    bool shortcut_verified = false;
    bool certified = false; // the returned path was certified free (verification certified)
    double time_s = 0.0, collision_time_s = 0.0, path_length_raw = 0.0, path_length = 0.0,
           shortcut_s = 0.0, verify_s = 0.0;
    // Narrowed problems: the goal's clearance before and after (measured), the growth (mm).
    double original_clearance_mm = 0.0, goal_clearance_mm = 0.0, growth_mm = 0.0;
};

template <class R, class F>
void for_each_field(R& r, F&& f) {
    f("job", r.j.index, ompl_property{});
    f("class", r.j.task, ompl_property{});
    f("problem", r.j.problem, ompl_property{});
    f("number", r.j.number, ompl_property{"problem number"});
    f("file", r.j.file, ompl_property{});
    f("planner", r.j.sampler, ompl_property{});
    f("run", r.j.run, ompl_property{"run"});
    f("seed", r.j.seed, ompl_property{});
    f("solved", r.solved, ompl_property{"solved"});
    f("verified", r.verified, ompl_property{"strictly verified"});
    f("status", r.status, ompl_property{});
    f("reason", r.reason, ompl_property{});
    f("samples", r.samples, ompl_property{"collision checked samples"});
    f("nodes", r.nodes, ompl_property{"graph states"});
    f("edges", r.edges, ompl_property{"graph motions"});
    f("motion_checks", r.motion_checks, ompl_property{"motion checks"});
    f("collision_checks", r.collision_checks, ompl_property{"collision checks"});
    f("path_waypoints", r.path_waypoints, ompl_property{"solution segments", true, true});
    f("path_length_raw", r.path_length_raw, ompl_property{"solution length", true});
    f("path_length", r.path_length, ompl_property{"simplified solution length", true});
    f("shortcuts", r.shortcuts, ompl_property{});
    f("shortcut_verified", r.shortcut_verified, ompl_property{});
    f("shortcut_s", r.shortcut_s, ompl_property{"simplification time", true});
    f("verify_checks", r.verify_checks, ompl_property{});
    f("certified", r.certified, ompl_property{});
    f("verify_queries", r.verify_queries, ompl_property{});
    f("verify_s", r.verify_s, ompl_property{});
    f("time_s", r.time_s, ompl_property{"time"});
    f("collision_time_s", r.collision_time_s, ompl_property{"collision time"});
    f("clearance_mm", r.j.clearance_mm, ompl_property{"target goal clearance mm"});
    f("original_clearance_mm", r.original_clearance_mm, ompl_property{});
    f("goal_clearance_mm", r.goal_clearance_mm, ompl_property{"goal clearance mm"});
    f("growth_mm", r.growth_mm, ompl_property{});
}

namespace {

using pcaprm::apps::robot_checker;
using pcaprm::apps::robot_task;
using vector = Eigen::VectorXd;
using path_type = std::vector<vector>;

// The robot checker with a call counter and the time spent in it (bench_runner.hpp).
using timed_robot_checker = timed_checker<robot_checker>;

// ---------------------------------------------------------------------------------------------
// Problems: loaded once per thread (the robot once per process), start and goal checked.

struct loaded_problem {
    std::string file;
    double clearance_mm = 0.0; // narrowed to this goal clearance (0: as written)
    std::optional<pcaprm::apps::narrowing> narrowed;
    std::optional<pcaprm::apps::scene_file> scene;
    std::optional<robot_task> task;
    std::optional<robot_checker> checker; // the prototype: each run copies it (shared geometry)
    std::string refused;                  // non-empty: why the problem cannot be planned
};

std::mutex robot_mutex;
std::vector<std::pair<pcaprm::robots::urdf_robot_options,
                      std::shared_ptr<const pcaprm::robots::urdf_robot>>>
    robots_loaded;

std::shared_ptr<const pcaprm::robots::urdf_robot>
shared_robot(const pcaprm::robots::urdf_robot_options& o) {
    std::lock_guard lock(robot_mutex);
    for (const auto& [k, r] : robots_loaded)
        if (pcaprm::apps::same_robot(k, o)) return r;
    auto r = std::make_shared<const pcaprm::robots::urdf_robot>(pcaprm::robots::load_urdf_robot(o));
    robots_loaded.emplace_back(o, r);
    return r;
}

// `clearance_mm` > 0: the problem narrowed to that goal clearance first (apps/narrowing.hpp,
// obstacles within `near` m of the goal grown); a level it cannot reach (above the goal's
// clearance, a start that collides after growing) is refused with the narrowing's message.
const loaded_problem& load_problem(const std::string& file, double clearance_mm, double near) {
    thread_local loaded_problem p;
    if (p.file == file && p.clearance_mm == clearance_mm && (p.task || !p.refused.empty()))
        return p;
    p = loaded_problem{};
    p.file = file;
    p.clearance_mm = clearance_mm;
    try {
        p.scene = pcaprm::apps::load_scene(file);
        if (clearance_mm > 0.0) {
            auto n = pcaprm::apps::narrow_scene(
                *p.scene, {.clearance = clearance_mm * 1e-3, .near = near}, file);
            p.scene = std::move(n.scene);
            p.narrowed = std::move(n.result);
        }
        std::shared_ptr<const pcaprm::robots::urdf_robot> robot;
        if (p.scene->urdf) {
            try {
                robot = shared_robot(pcaprm::apps::robot_options(*p.scene));
            } catch (const pcaprm::error&) {
                robot = nullptr; // load_robot_task reports it with the file and /robot
            }
        }
        p.task = pcaprm::apps::load_robot_task(*p.scene, robot);
        p.checker.emplace(pcaprm::apps::make_robot_task_checker(*p.task));
        for (const auto& [what, q] :
             {std::pair{"init", p.task->init}, std::pair{"goal", p.task->goal}}) {
            if (p.checker->is_valid(q)) continue;
            const auto c = p.checker->closest(q);
            throw pcaprm::error(pcaprm::errc::invalid_parameter,
                                file + ": /query/" + what + ": in collision: robot body '" +
                                    std::string(c.robot_shape) + "' with " +
                                    (c.self ? "robot body '" : "obstacle '") +
                                    std::string(c.other_shape) + "'");
        }
    } catch (const std::exception& e) {
        p.task.reset();
        p.checker.reset();
        p.refused = e.what();
    }
    return p;
}

// ---------------------------------------------------------------------------------------------
// The planners

struct planner_spec {
    std::string name;
    bool ompl = false;
    pcaprm::apps::sampler_kind kind = pcaprm::apps::sampler_kind::pca;
    pcaprm::apps::region_space regions = pcaprm::apps::region_space::joint;
    bool lean = false;    // verify_factor 1: no internal re-check of the found path
    bool sampled = false; // motion_check sampled: the found path re-sampled at 1/10 (before
                          // certified motions, every pcaprm planner did this)
    bool spheres = true;  // the checker's sphere tier (geometry/covering_spheres.hpp)
    bool lanes = true;    // motions in batches through the lanes tier (sphere_batch.hpp)
};

const std::vector<std::string> ompl_names = {"ompl-rrtconnect",
                                             "ompl-prm",
                                             "ompl-lazyprm",
                                             "ompl-bitrrt",
                                             "ompl-kpiece1",
                                             "ompl-rrtconnect-pca",
                                             "ompl-rrtconnect-certified",
                                             "ompl-rrtconnect-nospheres",
                                             "ompl-rrtconnect-nolanes"};

std::vector<planner_spec> all_planners() {
    std::vector<planner_spec> out;
    for (const int variant : {0, 1, 2, 3, 4}) // plain, -lean, -sampled, -nospheres, -nolanes
        for (const auto regions :
             {pcaprm::apps::region_space::joint, pcaprm::apps::region_space::tip})
            for (const std::string_view s : pcaprm::apps::sampler_kind_names)
                out.push_back({std::string(s) + "-" + pcaprm::apps::to_string(regions) +
                                   (variant == 1   ? "-lean"
                                    : variant == 2 ? "-sampled"
                                    : variant == 3 ? "-nospheres"
                                    : variant == 4 ? "-nolanes"
                                                   : ""),
                               false, *pcaprm::apps::sampler_kind_from_name(s), regions,
                               variant == 1, variant == 2, variant != 3, variant < 3});
    for (const auto& n : ompl_names)
        out.push_back({.name = n,
                       .ompl = true,
                       .spheres = n != "ompl-rrtconnect-nospheres",
                       .lanes = n != "ompl-rrtconnect-nospheres" &&
                                n != "ompl-rrtconnect-nolanes" &&
                                n != "ompl-rrtconnect-certified"});
    return out;
}

std::vector<planner_spec> planner_list(const std::string& arg) {
    const auto all = all_planners();
    if (arg == "all") return all;
    std::vector<planner_spec> out;
    for (const auto& n : split(arg)) {
        const auto it = std::find_if(all.begin(), all.end(),
                                     [&](const planner_spec& p) { return p.name == n; });
        if (it == all.end()) {
            std::string known;
            for (const auto& p : all)
                known += (known.empty() ? "" : ", ") + p.name;
            throw std::invalid_argument("--planners: unknown planner '" + n + "' (known: " + known +
                                        ", or all)");
        }
        if (std::none_of(out.begin(), out.end(), [&](const auto& p) { return p.name == n; }))
            out.push_back(*it);
    }
    if (out.empty()) throw std::invalid_argument("--planners is empty");
    return out;
}

struct bench_settings {
    double time_budget = 10.0;
    double resolution = 0.01;        // rad: the planners' motion checks
    double verify_resolution = 1e-3; // rad: the re-check of every returned path (sampled)
    // The check of every returned path: certified (collision/certified_motion.hpp) or sampled
    // at verify_resolution.
    pcaprm::path_check verification = pcaprm::path_check::certified;
    std::size_t smooth = 100;
    std::vector<std::string> settings; // --set, on top of the scene's
    std::vector<double> clearances_mm; // --clearances: the problems narrowed to each (mm)
    double near = 0.05;                // --near (m)
};

// pcaprm's options for a problem: the region space's defaults, the scene's settings, --set;
// the sample budget is the time budget's unless a setting names max_samples.
pcaprm::apps::robot_plan_options pcaprm_options(const pcaprm::apps::scene_file& scene,
                                                const planner_spec& p, const bench_settings& b) {
    auto o = pcaprm::apps::default_robot_options(p.regions);
    o.prm.max_samples = std::numeric_limits<std::size_t>::max() / 2;
    o.prm.resolution = b.resolution;
    std::vector<std::string> all = scene.settings;
    all.insert(all.end(), b.settings.begin(), b.settings.end());
    for (const auto& s : all)
        if (s.rfind("regions=", 0) != 0) pcaprm::apps::apply_setting(s, o);
    o.region_kind = p.regions; // the planner's name decides
    if (p.lean) {
        o.prm.verify_factor = 1.0;
        o.prm.motion_check = pcaprm::motion_checking::sampled;
    }
    if (p.sampled) o.prm.motion_check = pcaprm::motion_checking::sampled;
    o.prm.validate();
    return o;
}

// The robot checker behind OMPL's interface (a copy of the problem's prototype), timed.
class mbm_validity : public ob::StateValidityChecker {
public:
    mbm_validity(const ob::SpaceInformationPtr& si, robot_checker checker)
        : ob::StateValidityChecker(si), checker_(std::move(checker)), timed_{&checker_},
          dim_(si->getStateDimension()) {}
    bool isValid(const ob::State* s) const override {
        return timed_.is_valid(pcaprm::ompl_bridge::to_eigen(s, dim_));
    }
    [[nodiscard]] const timed_robot_checker& timed() const noexcept { return timed_; }

private:
    mutable robot_checker checker_;
    mutable timed_robot_checker timed_;
    std::size_t dim_;
};

void run_ompl(const planner_spec& p, const loaded_problem& lp, const bench_settings& b,
              mbm_record& r, path_type& path) {
    const robot_task& t = *lp.task;
    const auto n = static_cast<unsigned>(t.robot->dimension());
    auto space = std::make_shared<ob::RealVectorStateSpace>(n);
    ob::RealVectorBounds bounds(n);
    for (unsigned i = 0; i < n; ++i) {
        bounds.setLow(i, t.robot->lower()[i]);
        bounds.setHigh(i, t.robot->upper()[i]);
    }
    space->setBounds(bounds);
    og::SimpleSetup ss(space);
    const auto si = ss.getSpaceInformation();
    robot_checker checker = *lp.checker;
    checker.set_sphere_tier(p.spheres);
    checker.set_lanes_tier(checker.lanes_tier() && p.lanes);
    auto validity = std::make_shared<mbm_validity>(si, checker);
    ss.setStateValidityChecker(validity);
    // OMPL's resolution is a fraction of the space's maximum extent: the longest valid segment is
    // then b.resolution rad, pcaprm's step.
    si->setStateValidityCheckingResolution(b.resolution / space->getMaximumExtent());
    ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
    pcaprm::ompl_bridge::to_state(t.init, start.get());
    pcaprm::ompl_bridge::to_state(t.goal, goal.get());
    ss.setStartAndGoalStates(start, goal);
    const auto t0 = clock_type::now();
    if (p.name == "ompl-rrtconnect-certified") // edges proved free instead of sampled
        si->setMotionValidator(
            std::make_shared<
                pcaprm::ompl_bridge::certified_motion_validator<pcaprm::robots::urdf_robot>>(
                si, checker));
    // Motions in batches through the lanes tier, timed with the validity checker's checks.
    robot_checker motion_checker = checker;
    std::shared_ptr<pcaprm::ompl_bridge::batched_motion_validator<timed_robot_checker>> batched;
    if (p.lanes) {
        batched =
            std::make_shared<pcaprm::ompl_bridge::batched_motion_validator<timed_robot_checker>>(
                si, timed_robot_checker{&motion_checker});
        si->setMotionValidator(batched);
    }
    // "ompl-NAME[-variant]": OMPL's planner NAME (ompl/planners.hpp, the list bench_ompl_peer
    // shares), OMPL's defaults.
    const std::string base = p.name.substr(5, p.name.find('-', 5) - 5);
    ss.setPlanner(pcaprm::ompl_bridge::make_planner(base, si));
    if (p.name == "ompl-rrtconnect-pca") {
        // V_S seeded with free samples near the goal (the valid sampler's set), then half of
        // RRTConnect's targets drawn from it. Seeding is part of the run's time and checks.
        si->setup();
        pcaprm::ompl_bridge::pca_sampler_options opt;
        opt.goal = t.goal;
        opt.seed_radius = 0.1;
        opt.join_radius = 0.3;
        pcaprm::ompl_bridge::pca_valid_state_sampler seeded(si.get(), opt);
        space->setStateSamplerAllocator(pcaprm::ompl_bridge::pca_state_sampler_allocator(
            std::make_shared<pcaprm::adaptive_pca_sampler<>>(seeded.pca())));
    }
    ss.setup();
    const double used = std::chrono::duration<double>(clock_type::now() - t0).count();
    const ob::PlannerStatus st = ss.solve(std::max(1e-3, b.time_budget - used));
    r.time_s = std::chrono::duration<double>(clock_type::now() - t0).count();
    r.status = st.asString();
    const bool exact = st == ob::PlannerStatus::EXACT_SOLUTION;
    ob::PlannerData pd(si);
    ss.getPlannerData(pd);
    r.nodes = pd.numVertices();
    r.edges = pd.numEdges();
    r.collision_checks = validity->timed().calls;
    r.collision_time_s = validity->timed().seconds;
    if (batched) {
        r.collision_checks += batched->checker().calls;
        r.collision_time_s += batched->checker().seconds;
    }
    if (!exact) {
        r.reason = st == ob::PlannerStatus::TIMEOUT ? "time budget" : r.status;
        return;
    }
    for (const ob::State* s : ss.getSolutionPath().getStates())
        path.push_back(pcaprm::ompl_bridge::to_eigen(s, n));
}

void run_pcaprm(const planner_spec& p, const loaded_problem& lp, const bench_settings& b,
                mbm_record& r, path_type& path) {
    const auto o = pcaprm_options(*lp.scene, p, b);
    robot_checker checker = *lp.checker;
    checker.set_sphere_tier(p.spheres);
    checker.set_lanes_tier(checker.lanes_tier() && p.lanes);
    timed_robot_checker timed{&checker};
    std::mt19937_64 rng(r.j.seed);
    const auto res = pcaprm::apps::plan_robot(timed, *lp.task, p.kind, rng, o, nullptr,
                                              pcaprm::deadline_stop::after(b.time_budget));
    r.status = pcaprm::to_string(res.status);
    r.samples = res.samples;
    r.nodes = res.nodes;
    r.edges = res.edges;
    r.motion_checks = res.motion_checks;
    r.collision_checks = res.collision_checks;
    r.collision_time_s = timed.seconds;
    r.time_s = res.time_s;
    if (!res.solved()) {
        r.reason = res.status == pcaprm::plan_status::stopped ? "time budget" : res.message;
        return;
    }
    path = res.path;
}

mbm_record run_mbm_job(const mbm_job& j, const std::vector<planner_spec>& planners,
                       const bench_settings& b) {
    mbm_record r;
    r.j = j;
    const loaded_problem& lp = load_problem(j.file, j.clearance_mm, b.near);
    if (lp.narrowed) {
        r.original_clearance_mm = 1e3 * lp.narrowed->original;
        r.goal_clearance_mm = 1e3 * lp.narrowed->clearance;
        r.growth_mm = 1e3 * lp.narrowed->growth;
    }
    if (!lp.refused.empty()) {
        r.status = "refused";
        r.reason = lp.refused;
        return r;
    }
    const auto it = std::find_if(planners.begin(), planners.end(),
                                 [&](const planner_spec& p) { return p.name == j.sampler; });
    if (it == planners.end()) throw std::invalid_argument("unknown planner " + j.sampler);
    path_type path;
    if (it->ompl)
        run_ompl(*it, lp, b, r, path);
    else
        run_pcaprm(*it, lp, b, r, path);
    if (path.empty()) return r;
    // The strict re-check of the returned path on a fresh checker, then shortcutting and the
    // re-check of the shortcut path.
    const auto space = pcaprm::apps::robot_space(*lp.task->robot);
    robot_checker checker = *lp.checker;
    const auto tv = clock_type::now();
    const auto v =
        pcaprm::collision::check_path(space, checker, path, b.verification, b.verify_resolution);
    r.verify_s = std::chrono::duration<double>(clock_type::now() - tv).count();
    r.verified = v.valid;
    r.certified = v.certified;
    r.verify_checks = v.checks;
    r.verify_queries = v.queries;
    r.path_waypoints = path.size();
    r.path_length_raw = pcaprm::path_length(space, path);
    r.path_length = r.path_length_raw;
    if (!v.valid) {
        r.reason = b.verification == pcaprm::path_check::certified
                       ? "the returned path is not certified: " + v.detail
                       : "the returned path failed the re-check at " +
                             std::to_string(b.verify_resolution) + " rad (" +
                             (v.invalid_waypoint ? "waypoint " : "segment ") +
                             std::to_string(v.first_invalid) + ")";
        return r;
    }
    r.solved = true;
    if (b.smooth > 0) {
        const auto t0 = clock_type::now();
        path_type shorter = path;
        std::mt19937_64 rng(splitmix64(r.j.seed));
        r.shortcuts = pcaprm::shortcut_path(space, checker, shorter, b.resolution, b.smooth, rng);
        const auto vs = pcaprm::collision::check_path(space, checker, shorter, b.verification,
                                                      b.verify_resolution);
        r.shortcut_s = std::chrono::duration<double>(clock_type::now() - t0).count();
        r.shortcut_verified = vs.valid;
        r.verify_checks += vs.checks;
        if (vs.valid) r.path_length = pcaprm::path_length(space, shorter);
    }
    return r;
}

// ---------------------------------------------------------------------------------------------
// Finding the problems

// A temporary folder, removed with its contents at the end.
struct temporary_folder {
    fs::path path;
    temporary_folder() {
        std::string t = (fs::temp_directory_path() / "pcaprm-mbm-XXXXXX").string();
        if (!mkdtemp(t.data()))
            throw std::runtime_error("cannot make a temporary folder in " +
                                     fs::temp_directory_path().string());
        path = t;
    }
    temporary_folder(const temporary_folder&) = delete;
    temporary_folder& operator=(const temporary_folder&) = delete;
    ~temporary_folder() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

// Runs the converter (its one-line messages go to stderr as they are); throws when it refuses.
void convert(const std::string& converter, const std::vector<std::string>& args) {
    std::vector<std::string> argv_s{"python3", converter};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawnp(&pid, "python3", nullptr, nullptr, argv.data(), environ) != 0)
        throw std::runtime_error("cannot run python3 (the converter " + converter +
                                 " needs python3 and python3-yaml)");
    int status = 0;
    if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error("the converter " + converter +
                                 " refused the problems (its message is above)");
}

struct problem {
    std::string file, name, cls;
    int number = 0;
};

bool has_files(const fs::path& dir, const std::regex& re) {
    for (const auto& e : fs::directory_iterator(dir))
        if (std::regex_match(e.path().filename().string(), re)) return true;
    return false;
}

// The scene files of a folder, named <class>-NNNN.json (the converter's names; another name is
// a class of its own, number 0).
std::vector<problem> scene_files(const fs::path& dir) {
    std::vector<problem> out;
    const std::regex name_re("(.+)-([0-9]+)");
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() != ".json") continue;
        problem p;
        p.file = e.path().string();
        p.name = e.path().stem().string();
        std::smatch m;
        if (std::regex_match(p.name, m, name_re)) {
            p.cls = m[1];
            p.number = std::stoi(m[2]);
        } else {
            p.cls = p.name;
        }
        out.push_back(p);
    }
    std::sort(out.begin(), out.end(),
              [](const problem& a, const problem& b) { return a.name < b.name; });
    return out;
}

struct problem_options {
    std::string problems = PCAPRM_MBM_DEFAULT_PROBLEMS;
    std::string classes;
    std::size_t first = 0;
    std::string converter = PCAPRM_MBM_CONVERTER;
    std::string robot_dir; // the converter's --robot-dir (another robot than the Panda)
};

// The selected problems; what is not a folder of scene files is converted into `tmp` first.
std::vector<problem> find_problems(const problem_options& o, std::optional<temporary_folder>& tmp) {
    const fs::path in(o.problems);
    std::error_code ec;
    const auto st = fs::status(in, ec);
    if (ec || !fs::exists(st))
        throw std::invalid_argument("--problems " + o.problems + ": no such file or folder");
    std::vector<std::string> conv_args;
    fs::path folder;
    if (fs::is_regular_file(st)) {
        conv_args = {"--problems", o.problems};
    } else if (fs::is_directory(st)) {
        if (has_files(in, std::regex(".*\\.json"))) {
            if (!o.robot_dir.empty())
                throw std::invalid_argument(
                    "--robot-dir: " + o.problems +
                    " holds scene files, which name their robot; --robot-dir is for "
                    "MotionBenchMaker problems to convert");
            folder = in;
        } else if (has_files(in, std::regex("scene[0-9]+\\.yaml"))) {
            conv_args = {o.problems};
        } else {
            std::vector<std::string> classes;
            // <class>_<robot> folders of sceneNNNN.yaml files (the converter's class folders).
            for (const auto& e : fs::directory_iterator(in))
                if (e.is_directory() &&
                    std::regex_match(e.path().filename().string(), std::regex(".+_.+")) &&
                    has_files(e.path(), std::regex("scene[0-9]+\\.yaml")))
                    classes.push_back(e.path().string());
            std::sort(classes.begin(), classes.end());
            if (classes.empty())
                throw std::invalid_argument(
                    "--problems " + o.problems +
                    ": no problems (no scene files *.json, no MotionBenchMaker sceneNNNN.yaml, no "
                    "<class>_<robot> folders)");
            conv_args = classes;
        }
    } else {
        throw std::invalid_argument("--problems " + o.problems +
                                    ": not a regular file or a folder");
    }
    if (folder.empty()) {
        tmp.emplace();
        folder = tmp->path;
        conv_args.insert(conv_args.end(), {"--out", folder.string()});
        if (!o.classes.empty()) conv_args.insert(conv_args.end(), {"--classes", o.classes});
        if (o.first > 0) conv_args.insert(conv_args.end(), {"--first", std::to_string(o.first)});
        if (!o.robot_dir.empty()) conv_args.insert(conv_args.end(), {"--robot-dir", o.robot_dir});
        std::fprintf(stderr, "converting %s with %s\n", o.problems.c_str(), o.converter.c_str());
        convert(o.converter, conv_args);
    }
    auto all = scene_files(folder);
    if (all.empty()) throw std::invalid_argument("--problems " + o.problems + ": no problems");
    std::set<std::string> known;
    for (const auto& p : all)
        known.insert(p.cls);
    std::set<std::string> wanted;
    for (const auto& c : split(o.classes)) {
        if (!known.count(c)) {
            std::string k;
            for (const auto& x : known)
                k += (k.empty() ? "" : ", ") + x;
            throw std::invalid_argument("--classes: no problems of class '" + c + "' in " +
                                        o.problems + " (its classes: " + k + ")");
        }
        wanted.insert(c);
    }
    std::vector<problem> out;
    std::map<std::string, std::size_t> per_class;
    for (const auto& p : all) {
        if (!wanted.empty() && !wanted.count(p.cls)) continue;
        if (o.first > 0 && per_class[p.cls] >= o.first) continue;
        ++per_class[p.cls];
        out.push_back(p);
    }
    return out;
}

// A class at a narrowing level: "cage@2mm" (0: the class).
std::string level_label(const std::string& cls, double clearance_mm) {
    if (clearance_mm <= 0.0) return cls;
    char buf[32];
    std::snprintf(buf, sizeof buf, "@%gmm", clearance_mm);
    return cls + buf;
}

// FNV-1a: a problem's name as a stable number (its runs' seeds).
constexpr std::uint64_t fnv1a(std::string_view s) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const char c : s)
        h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
    return h;
}

// ---------------------------------------------------------------------------------------------
// The tables

struct cell {
    std::size_t runs = 0, solved = 0, refused = 0;
    std::vector<double> times, solved_times, checks, lengths_raw, lengths, cps;
};

std::map<std::pair<std::string, std::string>, cell> cells_of(const std::vector<mbm_record>& records,
                                                             bool by_class) {
    std::map<std::pair<std::string, std::string>, cell> out;
    for (const auto& r : records) {
        cell& c = out[{by_class ? r.j.task : std::string("all"), r.j.sampler}];
        ++c.runs;
        if (r.status == "refused") ++c.refused;
        c.times.push_back(r.solved ? r.time_s : INFINITY);
        c.checks.push_back(static_cast<double>(r.collision_checks));
        if (r.collision_time_s > 0)
            c.cps.push_back(static_cast<double>(r.collision_checks) / r.collision_time_s);
        if (r.solved) {
            ++c.solved;
            c.solved_times.push_back(r.time_s);
            c.lengths_raw.push_back(r.path_length_raw);
            c.lengths.push_back(r.path_length);
        }
    }
    return out;
}

std::string ms(double s) {
    char buf[32];
    if (!std::isfinite(s)) return "-";
    std::snprintf(buf, sizeof buf, "%.1f", 1e3 * s);
    return buf;
}

void print_mbm(const std::vector<mbm_record>& records, const nlohmann::json& config) {
    const auto names = config.at("planners").get<std::vector<std::string>>();
    const auto classes = config.at("tasks").get<std::vector<std::string>>();
    std::printf("%zu problems, %zu runs each, time budget %.3g s, resolution %.4g rad, re-check "
                "at %.4g rad\n",
                config.at("problems").get<std::size_t>(), config.at("runs").get<std::size_t>(),
                config.at("time").get<double>(), config.at("resolution").get<double>(),
                config.at("verify_resolution").get<double>());
    const auto by_class = cells_of(records, true);
    const auto overall = cells_of(records, false);
    std::printf("times in ms; median and p95 count failed runs as infinite (-), max over solved "
                "runs; checks per run; length raw -> shortcut [rad]\n");
    for (const auto& cls : [&] {
             auto v = classes;
             v.push_back("all");
             return v;
         }()) {
        const auto& cells = cls == "all" ? overall : by_class;
        std::printf("\n%s\n%-26s %9s %9s %9s %9s %10s %11s %15s\n", cls.c_str(), "planner",
                    "solved", "median", "p95", "max", "checks", "checks/s", "length");
        for (const auto& n : names) {
            const auto it = cells.find({cls, n});
            if (it == cells.end()) continue;
            const cell& c = it->second;
            char solved[32];
            std::snprintf(solved, sizeof solved, "%zu/%zu", c.solved, c.runs);
            std::printf("%-26s %9s %9s %9s %9s %10.0f %11.0f %6.2f -> %5.2f\n", n.c_str(), solved,
                        ms(median(c.times)).c_str(), ms(quantile(c.times, 0.95)).c_str(),
                        ms(c.solved_times.empty()
                               ? NAN
                               : *std::max_element(c.solved_times.begin(), c.solved_times.end()))
                            .c_str(),
                        median(c.checks), median(c.cps), median(c.lengths_raw), median(c.lengths));
        }
    }
    // Per class: pcaprm's best configuration against OMPL's best (most solved, then the lowest
    // median), as a ratio of medians from this run.
    std::printf("\nbest per class (most solved, then lowest median); ratio = OMPL's median / "
                "pcaprm's\n%-18s %-26s %9s %9s  %-22s %9s %9s %8s\n",
                "class", "pcaprm", "solved", "median", "OMPL", "solved", "median", "ratio");
    std::size_t best_solved = 0, best_runs = 0;
    for (const auto& cls : classes) {
        const cell* best[2] = {nullptr, nullptr};
        std::string best_name[2];
        for (const auto& n : names) {
            const auto it = by_class.find({cls, n});
            if (it == by_class.end()) continue;
            const int side = n.rfind("ompl-", 0) == 0 ? 1 : 0;
            const cell& c = it->second;
            if (!best[side] || c.solved > best[side]->solved ||
                (c.solved == best[side]->solved && median(c.times) < median(best[side]->times))) {
                best[side] = &c;
                best_name[side] = n;
            }
        }
        if (best[0]) {
            best_solved += best[0]->solved;
            best_runs += best[0]->runs;
        }
        const auto show = [](const cell* c, char* s, std::size_t n) {
            if (c)
                std::snprintf(s, n, "%zu/%zu", c->solved, c->runs);
            else
                std::snprintf(s, n, "-");
        };
        char s0[32], s1[32];
        show(best[0], s0, sizeof s0);
        show(best[1], s1, sizeof s1);
        const double m0 = best[0] ? median(best[0]->times) : NAN;
        const double m1 = best[1] ? median(best[1]->times) : NAN;
        std::printf("%-18s %-26s %9s %9s  %-22s %9s %9s %8.2f\n", cls.c_str(), best_name[0].c_str(),
                    s0, ms(m0).c_str(), best_name[1].c_str(), s1, ms(m1).c_str(), m1 / m0);
    }
    if (best_runs > 0)
        std::printf("pcaprm's best configuration per class: %zu of %zu solved and verified\n",
                    best_solved, best_runs);
    std::size_t refused = 0;
    for (const auto& r : records)
        refused += r.status == "refused" ? 1 : 0;
    if (refused > 0) {
        std::printf("%zu runs refused (counted as failed above):\n", refused);
        std::set<std::string> seen;
        for (const auto& r : records)
            if (r.status == "refused" &&
                seen.insert(level_label(r.j.problem, r.j.clearance_mm)).second)
                std::printf("  %s: %s\n", level_label(r.j.problem, r.j.clearance_mm).c_str(),
                            r.reason.c_str());
    }
}

} // namespace
} // namespace bench

int main(int argc, char** argv) {
    using namespace bench;
    CLI::App app{"MotionBenchMaker problems: pcaprm's region PRM and OMPL's planners on the same "
                 "checker, resolution and time budget (docs/mbm.md)"};
    problem_options po;
    std::string planners_arg = "all";
    bench_settings bs;
    std::size_t runs = 1;
    std::uint64_t seed = 1;
    run_options ro;
    ro.threads = 1; // timed runs: one at a time unless asked
    app.add_option("--problems", po.problems,
                   "A folder of scene files, or VAMP's problems.tar.bz2 / MotionBenchMaker "
                   "folders (converted first)")
        ->capture_default_str();
    app.add_option("--classes", po.classes, "Comma-separated classes (default: all)");
    app.add_option("--first", po.first, "The first N problems of each class (0: all)")
        ->check(pcaprm::apps::count_in(0, 1'000'000));
    app.add_option("--converter", po.converter, "The MotionBenchMaker converter")
        ->capture_default_str();
    app.add_option("--robot-dir", po.robot_dir,
                   "The robot of the MotionBenchMaker problems to convert: a folder with one "
                   ".urdf and one .srdf (the converter's --robot-dir; default: the Panda)");
    app.add_option("--planners", planners_arg, "Comma-separated planners, or all")
        ->capture_default_str();
    app.add_option("--time", bs.time_budget, "Time budget per run [s]")
        ->check(pcaprm::apps::positive_number())
        ->check(CLI::Range(0.0, 86400.0))
        ->capture_default_str();
    app.add_option("--resolution", bs.resolution, "Motion-check step of every planner [rad]")
        ->check(pcaprm::apps::positive_number())
        ->capture_default_str();
    app.add_option("--verify-resolution", bs.verify_resolution,
                   "Step of the re-check of every returned path [rad]")
        ->check(pcaprm::apps::positive_number())
        ->capture_default_str();
    app.add_option("--verification", bs.verification,
                   "How every returned path is checked: certified (a proof) or sampled at "
                   "--verify-resolution")
        ->transform(CLI::CheckedTransformer(
            std::map<std::string, pcaprm::path_check>{{"certified", pcaprm::path_check::certified},
                                                      {"sampled", pcaprm::path_check::sampled}}))
        ->capture_default_str();
    app.add_option("--smooth", bs.smooth, "Shortcutting tries per solved path (0: none)")
        ->check(pcaprm::apps::count_in(0, 1'000'000))
        ->capture_default_str();
    app.add_option("--set", bs.settings,
                   "key=value: a pcaprm setting on top of each scene's (docs/settings.md)");
    app.add_option("--clearances", bs.clearances_mm,
                   "Goal clearances (mm, comma-separated): every problem narrowed to each "
                   "(apps/narrowing.hpp, pcaprm_narrow); a level above a problem's clearance, or "
                   "whose start then collides, is a refused run")
        ->delimiter(',')
        ->check(pcaprm::apps::positive_number());
    app.add_option("--near", bs.near,
                   "--clearances: obstacles within this distance of the robot at the goal grow [m]")
        ->check(pcaprm::apps::positive_number())
        ->capture_default_str();
    app.add_option("--runs", runs, "Runs per problem and planner")
        ->check(pcaprm::apps::count_in(1, 1'000'000))
        ->capture_default_str();
    app.add_option("--seed", seed, "Base seed")
        ->check(pcaprm::apps::count_in(0))
        ->capture_default_str();
    add_run_options(app, ro, "OMPL benchmark log (FILE.<class>.log if several classes)");
    if (const auto code = parse_command_line(app, argc, argv)) return *code;

    std::vector<planner_spec> planners;
    std::optional<temporary_folder> tmp;
    try {
        planners = planner_list(planners_arg);
        if (bs.verify_resolution > bs.resolution)
            throw std::invalid_argument(
                "--verify-resolution must not be coarser than --resolution");
        pcaprm::apps::robot_plan_options check;
        for (const auto& s : bs.settings)
            pcaprm::apps::apply_setting(s, check); // a bad --set is refused before any run
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(static_cast<std::uint32_t>(splitmix64(seed) & 0xffffffffu) | 1u);

    basic_experiment<mbm_job, mbm_record> e;
    e.name = "mbm";
    e.make_jobs = [&](nlohmann::json& config) {
        const auto problems = find_problems(po, tmp);
        std::vector<std::string> classes, names, problem_names;
        for (const auto& p : problems) {
            if (std::find(classes.begin(), classes.end(), p.cls) == classes.end())
                classes.push_back(p.cls);
            problem_names.push_back(p.name);
        }
        for (const auto& p : planners)
            names.push_back(p.name);
        // Problem-major: every planner runs problem p before any runs p + 1 (machine drift
        // affects all alike; each thread loads a problem once).
        // With --clearances, each problem at each level (the level a class of its own in the
        // tables: "cage@2mm"); a run's seed does not depend on the level (paired comparisons).
        std::vector<double> levels = bs.clearances_mm;
        if (levels.empty()) levels.push_back(0.0);
        if (!bs.clearances_mm.empty()) {
            classes.clear();
            for (const auto& p : problems)
                for (const double c : levels) {
                    const auto label = level_label(p.cls, c);
                    if (std::find(classes.begin(), classes.end(), label) == classes.end())
                        classes.push_back(label);
                }
        }
        std::vector<mbm_job> all;
        for (std::size_t r = 0; r < runs; ++r)
            for (const auto& p : problems)
                for (const double c : levels)
                    for (const auto& n : names)
                        all.push_back(mbm_job{all.size(), level_label(p.cls, c), p.name, p.number,
                                              p.file, n, r, run_seed(seed ^ fnv1a(p.name), r), c});
        config = {{"tasks", classes},
                  {"planners", names},
                  {"problems", problems.size()},
                  {"problem_names", problem_names},
                  {"source", po.problems},
                  {"runs", runs},
                  {"seed", seed},
                  {"time", bs.time_budget},
                  {"resolution", bs.resolution},
                  {"verify_resolution", bs.verify_resolution},
                  {"verification", pcaprm::to_string(bs.verification)},
                  {"smooth", bs.smooth},
                  {"settings", bs.settings},
                  {"clearances_mm", bs.clearances_mm},
                  {"near", bs.near}};
        return all;
    };
    e.run = [&](const mbm_job& j) { return run_mbm_job(j, planners, bs); };
    e.print = print_mbm;
    e.ompl_planner = [](const mbm_record& r) { return r.j.sampler; };
    return run_experiment(e, ro);
}
