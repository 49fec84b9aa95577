// Narrowness sweeps, the synthetic family (issue 29, docs/narrowness.md): the oblique slot of
// scenarios/oblique_slot.hpp (a point in [0, 1]^d, a thick oblique wall, a slot of width w narrow
// in one direction, the goal at its closed end) over dimension d and slot width w, planned by
// pcaprm's region PRM with each strategy in the V_S slot and by OMPL's planners on the same
// checker, at the same motion resolution, with a sample budget and a time budget:
//
//   bench_narrowness --dims 2,4,6,8,10,12 --widths 0.05,0.03,0.02,0.01 --runs 3 --json N.json
//   python3 benchmarks/narrowness_stats.py N.json      (Wilson intervals, bootstrap medians,
//                                                       paired sign tests; docs/narrowness.md)
//
// Planners: pca, gaussian, bridge, growth-region (pcaprm), ompl-rrtconnect, ompl-prm,
// ompl-kpiece1, ompl-bitrrt (OMPL's defaults, ompl/planners.hpp). Every returned path is
// re-checked at a tenth of the resolution on the slot's exact test ("verified"). pcaprm's runs
// are deterministic given the seed (the records of any --threads and --shard agree); OMPL's stop
// at the time budget, so their counts vary from run to run.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <pcaprm/apps/plan.hpp>
#include <pcaprm/ompl/planners.hpp>
#include <pcaprm/planner/path_tools.hpp>
#include <pcaprm/planner/region_family.hpp>
#include <pcaprm/scenarios/oblique_slot.hpp>
#include <pcaprm/space/box_space.hpp>

#include "bench_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

using namespace bench;

struct sweep_job {
    std::size_t index = 0;
    std::string task;    // the problem: "slot-d4-w0.02"
    int dim = 0;         // d
    double width = 0.0;  // w
    int narrow = 1;      // m: the directions the slot is narrow in (1 .. d - 1)
    std::string sampler; // the planner
    std::size_t run = 0;
    std::uint64_t seed = 0;
};

struct sweep_record {
    sweep_job j;
    bool solved = false;   // a path was returned and passed the re-check
    bool verified = false; // the returned path passed the re-check
    std::string status;
    std::size_t samples = 0, collision_checks = 0, nodes = 0, path_waypoints = 0;
    double path_length = 0.0, time_s = 0.0;
};

template <class R, class F>
void for_each_field(R& r, F&& f) {
    f("job", r.j.index, ompl_property{});
    f("problem", r.j.task, ompl_property{});
    f("dim", r.j.dim, ompl_property{"dimension"});
    f("width", r.j.width, ompl_property{"slot width"});
    f("narrow_dims", r.j.narrow, ompl_property{"narrow directions"});
    f("planner", r.j.sampler, ompl_property{});
    f("run", r.j.run, ompl_property{"run"});
    f("seed", r.j.seed, ompl_property{});
    f("solved", r.solved, ompl_property{"solved"});
    f("verified", r.verified, ompl_property{"strictly verified"});
    f("status", r.status, ompl_property{});
    f("samples", r.samples, ompl_property{"collision checked samples"});
    f("collision_checks", r.collision_checks, ompl_property{"collision checks"});
    f("nodes", r.nodes, ompl_property{"graph states"});
    f("path_waypoints", r.path_waypoints, ompl_property{"solution segments", true, true});
    f("path_length", r.path_length, ompl_property{"solution length", true});
    f("time_s", r.time_s, ompl_property{"time"});
}

namespace {

constexpr std::uint64_t fnv1a(std::string_view s) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const char c : s)
        h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
    return h;
}

using vector = Eigen::VectorXd;
using slot = pcaprm::scenarios::oblique_slot<>;

struct sweep_settings {
    double time_budget = 2.0;        // s per run
    std::size_t max_samples = 20000; // pcaprm's sample budget
    double resolution = 0.002;       // motion-check step (configuration units)
    // V_S (pca): the box's half-width in standard deviations, the forgetting window S (0: the
    // paper's), and the baselines' Gaussian / bridge sigma: --pca-sigmas, --pca-window, --sigma.
    double pca_sigmas = 3.0;
    std::size_t pca_window = 0;
    double sigma = 0.05;
    double delta_r = pcaprm::region_prm_parameters{}.delta_r; // R_S's radius (--delta-r)
    double delta_i = pcaprm::region_prm_parameters{}.delta_i; // I_S's radius (--delta-i)
};

// The slot's exact test, counted.
struct counted_slot {
    const slot* s;
    std::size_t calls = 0;
    [[nodiscard]] bool is_valid(const vector& q) {
        ++calls;
        return s->is_valid(q);
    }
};

[[nodiscard]] slot make_slot(int dim, double width, int narrow) {
    slot::options o;
    o.width = width;
    o.narrow_dims = narrow;
    return slot(static_cast<std::size_t>(dim), o);
}

void finish(sweep_record& r, const slot& s, const std::vector<vector>& path,
            const sweep_settings& b) {
    const auto space = pcaprm::box_space<>::unit_cube(static_cast<std::size_t>(s.start().size()));
    counted_slot strict{&s};
    const bool ok = !path.empty() && (path.front() - s.start()).norm() < 1e-9 &&
                    (path.back() - s.goal()).norm() < 1e-9 &&
                    pcaprm::verify_path(space, strict, path, b.resolution / 10.0).valid;
    r.verified = ok;
    r.solved = ok;
    r.path_waypoints = path.size();
    r.path_length = ok ? pcaprm::path_length(space, path) : 0.0;
}

sweep_record run_pcaprm(const sweep_job& j, const sweep_settings& b) {
    sweep_record r;
    r.j = j;
    const auto s = make_slot(j.dim, j.width, j.narrow);
    const auto n = static_cast<std::size_t>(j.dim);
    const auto space = pcaprm::box_space<>::unit_cube(n);
    counted_slot checker{&s};
    pcaprm::region_prm_parameters prm;
    prm.resolution = b.resolution;
    prm.max_samples = b.max_samples;
    prm.delta_r = b.delta_r;
    prm.delta_i = b.delta_i;
    const pcaprm::apps::strategy_options<Eigen::Dynamic> opt{
        b.pca_sigmas,
        1e-3,
        b.pca_window,
        pcaprm::baseline_region::component_ball,
        vector::Constant(static_cast<Eigen::Index>(n), b.sigma),
        vector::Constant(static_cast<Eigen::Index>(n), b.sigma),
        1};
    const pcaprm::ball_regions<vector> regions;
    std::mt19937_64 rng(j.seed);
    const auto kind = *pcaprm::apps::sampler_kind_from_name(j.sampler);
    const auto t0 = clock_type::now();
    const auto res = pcaprm::apps::plan_query(space, checker, regions, s.start(), s.goal(), kind,
                                              rng, prm, opt, pcaprm::space_distance{}, nullptr,
                                              pcaprm::deadline_stop::after(b.time_budget));
    r.time_s = std::chrono::duration<double>(clock_type::now() - t0).count();
    r.status = pcaprm::to_string(res.status);
    r.samples = res.samples;
    r.collision_checks = checker.calls;
    r.nodes = res.nodes;
    if (res.solved()) finish(r, s, res.path, b);
    return r;
}

sweep_record run_ompl(const sweep_job& j, const sweep_settings& b) {
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    sweep_record r;
    r.j = j;
    const auto s = make_slot(j.dim, j.width, j.narrow);
    const unsigned n = static_cast<unsigned>(j.dim);
    auto space = std::make_shared<ob::RealVectorStateSpace>(n);
    space->setBounds(0.0, 1.0);
    og::SimpleSetup ss(space);
    auto checker = std::make_shared<counted_slot>(counted_slot{&s});
    // One buffer per run, filled per check: no allocation inside OMPL's checks (pcaprm's
    // planners pass their configurations by reference; OMPL's must not pay a heap allocation
    // per check either, or their time-bound runs would be slowed). A run is one thread.
    auto buffer = std::make_shared<vector>(n);
    ss.setStateValidityChecker([checker, buffer, n](const ob::State* st) {
        const auto* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
        for (unsigned i = 0; i < n; ++i)
            (*buffer)[i] = v[i];
        return checker->is_valid(*buffer);
    });
    const auto si = ss.getSpaceInformation();
    si->setStateValidityCheckingResolution(b.resolution / space->getMaximumExtent());
    auto planner = pcaprm::ompl_bridge::make_planner(j.sampler.substr(5), si);
    // OMPL 1.5's projection of a RealVectorStateSpace of 2 or fewer dimensions (the identity)
    // fails an Eigen assertion inside libompl when KPIECE1 projects (a Ref resized); the
    // orthogonal projection on the same coordinates means the same and works.
    if (auto kpiece = std::dynamic_pointer_cast<og::KPIECE1>(planner); kpiece && n <= 2) {
        std::vector<unsigned> axes(n);
        for (unsigned i = 0; i < n; ++i)
            axes[i] = i;
        kpiece->setProjectionEvaluator(
            std::make_shared<ob::RealVectorOrthogonalProjectionEvaluator>(space.get(), axes));
    }
    ss.setPlanner(planner);
    ob::ScopedState<> start(space), goal(space);
    for (unsigned i = 0; i < n; ++i) {
        start[i] = s.start()[i];
        goal[i] = s.goal()[i];
    }
    ss.setStartAndGoalStates(start, goal);
    ss.setup();
    const auto t0 = clock_type::now();
    const auto status = ss.solve(b.time_budget);
    r.time_s = std::chrono::duration<double>(clock_type::now() - t0).count();
    r.status = status == ob::PlannerStatus::EXACT_SOLUTION ? "solved" : status.asString();
    r.collision_checks = checker->calls;
    r.samples = checker->calls;
    ob::PlannerData data(si);
    ss.getPlannerData(data);
    r.nodes = data.numVertices();
    if (status == ob::PlannerStatus::EXACT_SOLUTION) {
        std::vector<vector> path;
        for (const auto* st : ss.getSolutionPath().getStates()) {
            const auto* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
            vector q(n);
            for (unsigned i = 0; i < n; ++i)
                q[i] = v[i];
            path.push_back(q);
        }
        finish(r, s, path, b);
    }
    return r;
}

const std::vector<std::string> all_planners = {"pca",           "gaussian",        "bridge",
                                               "growth-region", "ompl-rrtconnect", "ompl-prm",
                                               "ompl-kpiece1",  "ompl-bitrrt"};

template <class T>
std::vector<T> parse_list(const std::string& text, const char* flag) {
    std::vector<T> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        std::size_t used = 0;
        double v = 0.0;
        try {
            v = std::stod(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != item.size() || item.empty() || !std::isfinite(v))
            throw std::invalid_argument(std::string(flag) + ": '" + item + "' is not a number");
        out.push_back(static_cast<T>(v));
        if (static_cast<double>(out.back()) != v)
            throw std::invalid_argument(std::string(flag) + ": '" + item + "' is not an integer");
    }
    if (out.empty()) throw std::invalid_argument(std::string(flag) + ": empty list");
    return out;
}

std::string problem_name(int dim, double width, int narrow) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "slot-d%d-w%g-m%d", dim, width, narrow);
    return buf;
}

void print_table(const std::vector<sweep_record>& rs, const nlohmann::json&) {
    std::map<std::pair<std::string, std::string>, std::pair<int, int>> solved;
    std::vector<std::string> problems, planners;
    for (const auto& r : rs) {
        auto& c = solved[{r.j.task, r.j.sampler}];
        c.first += r.solved ? 1 : 0;
        c.second += 1;
        if (std::find(problems.begin(), problems.end(), r.j.task) == problems.end())
            problems.push_back(r.j.task);
        if (std::find(planners.begin(), planners.end(), r.j.sampler) == planners.end())
            planners.push_back(r.j.sampler);
    }
    std::printf("%-18s", "problem");
    for (const auto& p : planners)
        std::printf(" %15s", p.c_str());
    std::printf("\n");
    for (const auto& pr : problems) {
        std::printf("%-18s", pr.c_str());
        for (const auto& p : planners) {
            const auto c = solved[{pr, p}];
            char cell[32];
            std::snprintf(cell, sizeof cell, "%d/%d", c.first, c.second);
            std::printf(" %15s", cell);
        }
        std::printf("\n");
    }
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Narrowness sweeps on the synthetic oblique slot: pcaprm's strategies and OMPL's "
                 "planners against dimension and slot width (docs/narrowness.md)"};
    std::string dims_arg = "2,4,6,8,10,12", widths_arg = "0.05,0.03,0.02,0.01",
                planners_arg = "all", narrow_arg = "1";
    std::size_t runs = 3;
    std::uint64_t seed = 1;
    sweep_settings bs;
    run_options ro;
    app.add_option("--dims", dims_arg, "Comma-separated dimensions d (2 .. 64)")
        ->capture_default_str();
    app.add_option("--widths", widths_arg, "Comma-separated slot widths (0, 0.2]")
        ->capture_default_str();
    app.add_option("--planners", planners_arg, "Comma-separated planners, or all")
        ->capture_default_str();
    app.add_option("--narrow", narrow_arg,
                   "Comma-separated numbers of directions the slot is narrow in: 1 .. d-1, or "
                   "'all' (d - 1: a corridor)")
        ->capture_default_str();
    app.add_option("--time", bs.time_budget, "Time budget per run [s]")
        ->check(CLI::PositiveNumber & CLI::Range(0.0, 86400.0))
        ->capture_default_str();
    app.add_option("--max-samples", bs.max_samples, "pcaprm's sample budget")
        ->check(pcaprm::apps::count_in(1, 1'000'000'000))
        ->capture_default_str();
    app.add_option("--resolution", bs.resolution, "Motion-check step of every planner")
        ->check(CLI::PositiveNumber & CLI::Range(0.0, 0.1))
        ->capture_default_str();
    app.add_option("--pca-sigmas", bs.pca_sigmas,
                   "pca: V_S's half-width in standard deviations of the free samples")
        ->check(CLI::PositiveNumber & CLI::Range(0.0, 100.0))
        ->capture_default_str();
    app.add_option("--pca-window", bs.pca_window,
                   "pca: the forgetting window S of the covariance (0: the paper's, every sample)")
        ->check(pcaprm::apps::count_in(0, 1'000'000'000))
        ->capture_default_str();
    app.add_option("--sigma", bs.sigma, "gaussian, bridge: the per-coordinate sigma")
        ->check(CLI::PositiveNumber & CLI::Range(0.0, 1.0))
        ->capture_default_str();
    app.add_option("--delta-r", bs.delta_r, "R_S's radius (free samples in it form S)")
        ->check(CLI::PositiveNumber & CLI::Range(0.0, 1.0))
        ->capture_default_str();
    app.add_option("--delta-i", bs.delta_i, "I_S's radius (and delta_M's start and step)")
        ->check(CLI::PositiveNumber & CLI::Range(0.0, 1.0))
        ->capture_default_str();
    app.add_option("--runs", runs, "Runs per problem and planner")
        ->check(pcaprm::apps::count_in(1, 1'000'000))
        ->capture_default_str();
    app.add_option("--seed", seed, "Base seed")
        ->check(pcaprm::apps::count_in(0))
        ->capture_default_str();
    add_run_options(app, ro, "OMPL benchmark log (FILE.<problem>.log if several problems)");
    if (const auto code = parse_command_line(app, argc, argv)) return *code;

    std::vector<int> dims;
    std::vector<double> widths;
    std::vector<std::string> planners;
    std::vector<int> narrows; // 0: all (d - 1)
    try {
        dims = parse_list<int>(dims_arg, "--dims");
        widths = parse_list<double>(widths_arg, "--widths");
        for (const int d : dims)
            if (d < 2 || d > 64)
                throw std::invalid_argument("--dims: " + std::to_string(d) + " is outside 2 .. 64");
        for (const double w : widths)
            if (!(w > 0.0 && w <= 0.2))
                throw std::invalid_argument("--widths: " + std::to_string(w) +
                                            " is outside (0, 0.2]");
        if (planners_arg == "all") {
            planners = all_planners;
        } else {
            std::stringstream in(planners_arg);
            std::string p;
            while (std::getline(in, p, ','))
                if (std::find(all_planners.begin(), all_planners.end(), p) == all_planners.end()) {
                    std::string known;
                    for (const auto& k : all_planners)
                        known += (known.empty() ? "" : ", ") + k;
                    throw std::invalid_argument("--planners: unknown planner '" + p + "' (" +
                                                known + ", or all)");
                } else {
                    planners.push_back(p);
                }
        }
        {
            std::stringstream in(narrow_arg);
            std::string m;
            while (std::getline(in, m, ','))
                if (m == "all")
                    narrows.push_back(0);
                else
                    for (const int v : parse_list<int>(m, "--narrow"))
                        narrows.push_back(v);
            if (narrows.empty()) throw std::invalid_argument("--narrow: empty list");
        }
        for (const int d : dims) // every problem is well formed before any run
            for (const double w : widths)
                for (const int m : narrows)
                    if (m == 0 || m <= d - 1)
                        (void)make_slot(d, w, m == 0 ? d - 1 : m);
                    else
                        throw std::invalid_argument("--narrow: " + std::to_string(m) +
                                                    " directions in dimension " +
                                                    std::to_string(d) + " (at most d - 1)");
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(static_cast<std::uint32_t>(splitmix64(seed) & 0xffffffffu) | 1u);

    basic_experiment<sweep_job, sweep_record> e;
    e.name = "narrowness";
    e.make_jobs = [&](nlohmann::json& config) {
        std::vector<sweep_job> all;
        std::vector<std::string> problems;
        for (std::size_t r = 0; r < runs; ++r)
            for (const int d : dims)
                for (const double w : widths)
                    for (std::size_t k = 0; k < narrows.size(); ++k) {
                        const int m = narrows[k] == 0 ? d - 1 : narrows[k];
                        // "1,all" in 2-D names one problem twice: once.
                        bool seen = false;
                        for (std::size_t i = 0; i < k; ++i)
                            seen = seen || (narrows[i] == 0 ? d - 1 : narrows[i]) == m;
                        if (seen) continue;
                        const auto name = problem_name(d, w, m);
                        if (r == 0) problems.push_back(name);
                        for (const auto& p : planners)
                            all.push_back(sweep_job{all.size(), name, d, w, m, p, r,
                                                    run_seed(seed ^ fnv1a(name), r)});
                    }
        config = {{"tasks", problems},
                  {"dims", dims},
                  {"widths", widths},
                  {"planners", planners},
                  {"runs", runs},
                  {"seed", seed},
                  {"time", bs.time_budget},
                  {"max_samples", bs.max_samples},
                  {"resolution", bs.resolution},
                  {"narrow", narrow_arg},
                  {"pca_sigmas", bs.pca_sigmas},
                  {"pca_window", bs.pca_window},
                  {"sigma", bs.sigma},
                  {"delta_r", bs.delta_r},
                  {"delta_i", bs.delta_i},
                  {"family", "oblique_slot (scenarios/oblique_slot.hpp)"}};
        return all;
    };
    e.run = [&](const sweep_job& j) {
        return j.sampler.rfind("ompl-", 0) == 0 ? run_ompl(j, bs) : run_pcaprm(j, bs);
    };
    e.print = print_table;
    e.ompl_planner = [](const sweep_record& r) { return r.j.sampler; };
    return run_experiment(e, ro);
}
