#pragma once
// The TX90 + SAH benchmarks' jobs and records (Table 1, Fig. 6, the OMPL peers) on top of the
// generic runner (bench_runner.hpp).
//
// Determinism: a run's result depends only on (task, sampler, parameters, seed) and its seed only
// on --seed and the run index, so the records are identical for every --threads and --shard.
#include "bench_runner.hpp"

#include <pcaprm/apps/grasp_cli.hpp>
#include <pcaprm/apps/task_files.hpp>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace bench {

using pcaprm::robots::tx90_sah;
using configuration = tx90_sah::configuration;

// pcaprm::apps::plan_grasp with the checker wrapped in timed_checker: the same space, regions,
// strategies and draws (so the same result for the same rng), plus the time spent in is_valid.
template <class Rng>
[[nodiscard]] pcaprm::plan_result<configuration>
plan_grasp_timed(const pcaprm::tasks::task& t, pcaprm::apps::sampler_kind kind, Rng& rng,
                 const pcaprm::apps::grasp_options& o, double& collision_s) {
    auto base = pcaprm::apps::make_tx90_sah_checker(t, o.level, o.narrow);
    timed_checker<decltype(base)> checker{&base};
    auto r = pcaprm::apps::plan_grasp(checker, t, kind, rng, o);
    collision_s = checker.seconds;
    return r;
}

// ---------------------------------------------------------------------------------------------
// Jobs and records

struct job {
    std::size_t index = 0; // position in the full (unsharded) job list
    std::string task, sampler, profile = "strict";
    std::size_t run = 0;
    std::uint64_t seed = 0;
    // Effective values (the profile's, or an explicit override), recorded with every run.
    int k_vs = 10, k_ms = 1;
    std::size_t max_samples = 40000;
    std::vector<std::string> settings; // key=value overrides on top of the profile (--set)
};

struct record {
    job j;
    bool solved = false;
    bool verified = false;  // solved and collision-free under the check of the returned path
    bool certified = false; // ... certified free (verification certified, the default)
    std::string status;
    std::size_t samples = 0, attempts = 0, free_samples = 0, nodes = 0, edges = 0,
                motion_checks = 0, motion_config_checks = 0, collision_checks = 0, pca_set_size = 0,
                rejected_edges = 0, path_waypoints = 0, verify_checks = 0, verify_queries = 0,
                certification_queries = 0;
    double time_s = 0.0, collision_time_s = 0.0, path_length = 0.0, verify_s = 0.0;
};

// Every field of a record, declared once: the JSON and CSV columns (in this order) and the OMPL
template <class R, class F>
void for_each_field(R& r, F&& f) {
    f("job", r.j.index, ompl_property{});
    f("task", r.j.task, ompl_property{});
    f("sampler", r.j.sampler, ompl_property{});
    f("profile", r.j.profile, ompl_property{});
    f("settings", r.j.settings, ompl_property{});
    f("run", r.j.run, ompl_property{"run"});
    f("seed", r.j.seed, ompl_property{});
    f("k_vs", r.j.k_vs, ompl_property{"k vs"});
    f("k_ms", r.j.k_ms, ompl_property{"k ms"});
    f("max_samples", r.j.max_samples, ompl_property{});
    f("solved", r.solved, ompl_property{"solved"});
    f("verified", r.verified, ompl_property{"strictly verified"});
    f("status", r.status, ompl_property{});
    f("samples", r.samples, ompl_property{"collision checked samples"});
    f("attempts", r.attempts, ompl_property{"sampler attempts"});
    f("free_samples", r.free_samples, ompl_property{"free samples"});
    f("nodes", r.nodes, ompl_property{"graph states"});
    f("edges", r.edges, ompl_property{"graph motions"});
    f("motion_checks", r.motion_checks, ompl_property{"motion checks"});
    f("motion_config_checks", r.motion_config_checks, ompl_property{"motion collision checks"});
    f("collision_checks", r.collision_checks, ompl_property{"collision checks"});
    f("pca_set_size", r.pca_set_size, ompl_property{"pca set size"});
    f("rejected_edges", r.rejected_edges, ompl_property{});
    f("path_waypoints", r.path_waypoints, ompl_property{"solution segments", true, true});
    f("path_length", r.path_length, ompl_property{"solution length", true});
    f("verify_checks", r.verify_checks, ompl_property{});
    f("certified", r.certified, ompl_property{});
    f("verify_queries", r.verify_queries, ompl_property{});
    f("certification_queries", r.certification_queries, ompl_property{});
    f("time_s", r.time_s, ompl_property{"time"});
    f("collision_time_s", r.collision_time_s, ompl_property{"collision time"});
    f("verify_s", r.verify_s, ompl_property{});
}

// One value as CSV / OMPL log text: integers in full, reals with 9 digits, flags as 0 / 1,
// lists joined by ';'.
[[nodiscard]] inline pcaprm::apps::grasp_options job_options(const job& j) {
    using namespace pcaprm::apps;
    const auto scene = load_task_scene(j.task);
    const auto kind = sampler_kind_from_name(j.sampler);
    const auto profile = grasp_profile_from_name(j.profile);
    if (!kind) throw std::invalid_argument("unknown sampler " + j.sampler);
    if (!profile) throw std::invalid_argument("unknown profile " + j.profile);
    return options_with_settings(*profile, scene, *kind, j.settings);
}

// A job with its effective k_VS, k_MS and budget filled in from its options; explicit values
// (>= 0 / > 0) override the profile.
[[nodiscard]] inline job make_job(std::size_t index, std::string task, std::string sampler,
                                  std::string profile, std::size_t run, std::uint64_t seed,
                                  std::vector<std::string> settings, int k_vs = -1, int k_ms = -1,
                                  std::size_t max_samples = 0) {
    job j{index, std::move(task),    std::move(sampler), std::move(profile), run, seed, 0, 0,
          0,     std::move(settings)};
    const auto o = job_options(j);
    j.k_vs = k_vs >= 0 ? k_vs : o.prm.k_vs;
    j.k_ms = k_ms >= 0 ? k_ms : o.prm.k_ms;
    j.max_samples = max_samples > 0 ? max_samples : o.prm.max_samples;
    return j;
}

// One planning run, then the strict re-check of its path (every waypoint, every segment at
// strict_verification_resolution, full self-collision), whatever the profile. `timed`: through
// plan_grasp_timed (collision time measured), else through pcaprm::apps::plan_grasp itself
// (collision_time_s = 0), for cross-checking.
[[nodiscard]] inline record run_job(const job& j, bool timed) {
    using namespace pcaprm::apps;
    const auto task = pcaprm::apps::load_task(j.task);
    const auto kind = *sampler_kind_from_name(j.sampler);
    grasp_options opt = job_options(j);
    opt.prm.k_vs = j.k_vs;
    opt.prm.k_ms = j.k_ms;
    opt.prm.max_samples = j.max_samples;
    opt.prm.validate();
    std::mt19937_64 rng(j.seed);
    record r;
    r.j = j;
    pcaprm::plan_result<configuration> p;
    if (timed)
        p = plan_grasp_timed(task, kind, rng, opt, r.collision_time_s);
    else
        p = plan_grasp(task, kind, rng, opt);
    r.solved = p.solved();
    r.status = pcaprm::to_string(p.status);
    r.samples = p.samples;
    r.attempts = p.attempts;
    r.free_samples = p.free_samples;
    r.nodes = p.nodes;
    r.edges = p.edges;
    r.motion_checks = p.motion_checks;
    r.motion_config_checks = p.motion_config_checks;
    r.collision_checks = p.collision_checks;
    r.pca_set_size = p.pca_set_size;
    r.rejected_edges = p.rejected_edges;
    r.path_waypoints = p.path.size();
    r.path_length = p.solved() ? path_length(p.path) : 0.0;
    r.time_s = p.time_s;
    r.certification_queries = p.certification_queries;
    if (p.solved()) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto v = check_path(task, self_collision::full, p.path, opt.verification);
        r.verify_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        r.verified = v.valid;
        r.certified = v.certified;
        r.verify_checks = v.checks;
        r.verify_queries = v.queries;
    }
    return r;
}

// ---------------------------------------------------------------------------------------------
// The programs' shared command line and flow: jobs -> shard -> runs -> table -> CSV, JSON, OMPL
// log (or --merge of shard outputs -> table -> outputs).

// What every experiment takes: the tasks, how many runs, the base seed.
struct experiment_options {
    std::string tasks = "t-object,yellow-can";
    std::size_t runs = 1;
    std::uint64_t seed = 1;
};

inline void add_experiment_options(CLI::App& app, experiment_options& o, const char* runs_help) {
    app.add_option("--tasks", o.tasks, "Comma-separated tasks")->capture_default_str();
    app.add_option("--runs", o.runs, runs_help)
        ->check(pcaprm::apps::count_in(1, 1'000'000))
        ->capture_default_str();
    app.add_option("--seed", o.seed, "Base seed; run i uses bench::run_seed(seed, i)")
        ->check(pcaprm::apps::count_in(0))
        ->capture_default_str();
}

// The sample-budget flags that are not registry shortcuts (bench_fig6's per-task budgets,
// bench_ompl_peer's --max-samples) take the registry's rule for max_samples: an integer in
// [1, 10^9], worded as the setting (`--max-samples-t-object: setting max_samples: '0' is not an
// integer in [1, 1000000000]`).
[[nodiscard]] inline CLI::Validator max_samples_check() {
    return pcaprm::apps::setting_check(*pcaprm::apps::find_setting("max_samples"));
}

// At most this many runs per experiment (runs x tasks x samplers x profiles or grid cells): the
// job list and the records are held in memory before any run starts. Repeated list entries
// (--tasks t-object,t-object,..., --grid 1,1,1,...) count as often as they are given.
inline constexpr std::size_t max_total_runs = 10'000'000;

// Throws, before any job is made, if `factors` multiply to more than max_total_runs; `what`
// names them ("--runs 1000000 x 2 tasks x 3 samplers").
inline void check_total_runs(std::initializer_list<std::size_t> factors, const std::string& what) {
    long double total = 1.0L;
    for (const auto f : factors)
        total *= static_cast<long double>(f);
    if (total <= static_cast<long double>(max_total_runs)) return;
    const std::string n = total < 1e18L ? std::to_string(static_cast<std::uint64_t>(total))
                                        : std::string("more than 10^18");
    throw std::invalid_argument(what + " = " + n + " runs, at most " +
                                std::to_string(max_total_runs) + " (bench::max_total_runs)");
}

// How the runs are executed and where the results go.
[[nodiscard]] inline std::vector<std::string> task_list(const std::string& arg) {
    const auto tasks = split(arg);
    if (tasks.empty()) throw std::invalid_argument("--tasks is empty");
    for (const auto& t : tasks)
        (void)pcaprm::apps::task_file(t); // throws naming the task and the shipped ones
    return tasks;
}

using experiment = basic_experiment<job, record>;

} // namespace bench
