#pragma once
// Shared machinery of the Table 1 and Fig. 6 benchmarks: deterministic per-run seeds, a thread
// pool with a progress line, --shard i/N, per-run records as CSV / JSON, the OMPL benchmark log,
// and merging shard outputs.
//
// Determinism: a run's result depends only on (task, sampler, parameters, seed) and its seed only
// on --seed and the run index, so the records are identical for every --threads and --shard.
#include <nlohmann/json.hpp>

#include <pcaprm/apps/atomic_file.hpp>
#include <pcaprm/apps/cli.hpp>
#include <pcaprm/robots/grasp_profiles.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <unistd.h>

namespace bench {

using pcaprm::robots::tx90_sah;
using configuration = tx90_sah::configuration;
using clock_type = std::chrono::steady_clock;

// ---------------------------------------------------------------------------------------------
// Seeds

[[nodiscard]] constexpr std::uint64_t splitmix64(std::uint64_t x) noexcept {
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}

// The seed of run `run` (0-based) under --seed `base`. The same run index gets the same seed for
// every task, sampler and grid cell (common random numbers across the compared configurations).
[[nodiscard]] constexpr std::uint64_t run_seed(std::uint64_t base, std::size_t run) noexcept {
    return splitmix64(splitmix64(base) ^ (0xD1B54A32D192ED03ULL * (run + 1)));
}

// ---------------------------------------------------------------------------------------------
// A checker that times every check (steady_clock, two reads per check, ~40 ns against several
// microseconds per FCL check).

template <class Checker>
struct timed_checker {
    Checker* inner = nullptr;
    double seconds = 0.0;
    std::size_t calls = 0;
    [[nodiscard]] bool is_valid(const configuration& q) {
        const auto t0 = clock_type::now();
        const bool ok = inner->is_valid(q);
        seconds += std::chrono::duration<double>(clock_type::now() - t0).count();
        ++calls;
        return ok;
    }
};

// pcaprm::robots::plan_grasp with the checker wrapped in timed_checker: the same space, regions,
// strategies and draws (so the same result for the same rng), plus the time spent in is_valid.
template <class Rng>
[[nodiscard]] pcaprm::plan_result<configuration>
plan_grasp_timed(const pcaprm::tasks::task& t, pcaprm::robots::sampler_kind kind, Rng& rng,
                 const pcaprm::robots::grasp_options& o, double& collision_s) {
    auto base = pcaprm::robots::make_tx90_sah_checker(t, o.level);
    timed_checker<decltype(base)> checker{&base};
    auto r = pcaprm::robots::plan_grasp_with(checker, t, kind, rng, o);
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
    bool verified = false; // solved and collision-free under the strict re-check
    std::string status;
    std::size_t samples = 0, attempts = 0, free_samples = 0, nodes = 0, edges = 0,
                motion_checks = 0, motion_config_checks = 0, collision_checks = 0, pca_set_size = 0,
                rejected_edges = 0, path_waypoints = 0, verify_checks = 0;
    double time_s = 0.0, collision_time_s = 0.0, path_length = 0.0;
};

inline nlohmann::json to_json(const record& r) {
    return {{"job", r.j.index},
            {"task", r.j.task},
            {"sampler", r.j.sampler},
            {"profile", r.j.profile},
            {"settings", r.j.settings},
            {"run", r.j.run},
            {"seed", r.j.seed},
            {"k_vs", r.j.k_vs},
            {"k_ms", r.j.k_ms},
            {"max_samples", r.j.max_samples},
            {"solved", r.solved},
            {"verified", r.verified},
            {"status", r.status},
            {"samples", r.samples},
            {"attempts", r.attempts},
            {"free_samples", r.free_samples},
            {"nodes", r.nodes},
            {"edges", r.edges},
            {"motion_checks", r.motion_checks},
            {"motion_config_checks", r.motion_config_checks},
            {"collision_checks", r.collision_checks},
            {"pca_set_size", r.pca_set_size},
            {"rejected_edges", r.rejected_edges},
            {"path_waypoints", r.path_waypoints},
            {"path_length", r.path_length},
            {"verify_checks", r.verify_checks},
            {"time_s", r.time_s},
            {"collision_time_s", r.collision_time_s}};
}

inline record from_json(const nlohmann::json& x) {
    record r;
    r.j.index = x.at("job");
    r.j.task = x.at("task");
    r.j.sampler = x.at("sampler");
    r.j.profile = x.at("profile");
    r.j.settings = x.at("settings").get<std::vector<std::string>>();
    r.j.run = x.at("run");
    r.j.seed = x.at("seed");
    r.j.k_vs = x.at("k_vs");
    r.j.k_ms = x.at("k_ms");
    r.j.max_samples = x.at("max_samples");
    r.solved = x.at("solved");
    r.verified = x.at("verified");
    r.status = x.at("status");
    r.samples = x.at("samples");
    r.attempts = x.at("attempts");
    r.free_samples = x.at("free_samples");
    r.nodes = x.at("nodes");
    r.edges = x.at("edges");
    r.motion_checks = x.at("motion_checks");
    r.motion_config_checks = x.at("motion_config_checks");
    r.collision_checks = x.at("collision_checks");
    r.pca_set_size = x.at("pca_set_size");
    r.rejected_edges = x.at("rejected_edges");
    r.path_waypoints = x.at("path_waypoints");
    r.path_length = x.at("path_length");
    r.verify_checks = x.at("verify_checks");
    r.time_s = x.at("time_s");
    r.collision_time_s = x.at("collision_time_s");
    return r;
}

// The options of a job: its profile for its task and sampler, then its --set overrides, then
// the effective k_VS, k_MS and budget it records.
[[nodiscard]] inline pcaprm::robots::grasp_options job_options(const job& j) {
    using namespace pcaprm::robots;
    const auto task = pcaprm::tasks::task_by_name(j.task);
    const auto kind = sampler_kind_from_name(j.sampler);
    const auto profile = grasp_profile_from_name(j.profile);
    if (!task) throw std::invalid_argument("unknown task " + j.task);
    if (!kind) throw std::invalid_argument("unknown sampler " + j.sampler);
    if (!profile) throw std::invalid_argument("unknown profile " + j.profile);
    grasp_options o = profile_options(*profile, *task, *kind);
    for (const auto& s : j.settings)
        apply_setting(s, o);
    o.prm.validate();
    return o;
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
// plan_grasp_timed (collision time measured), else through pcaprm::robots::plan_grasp itself
// (collision_time_s = 0), for cross-checking.
[[nodiscard]] inline record run_job(const job& j, bool timed) {
    using namespace pcaprm::robots;
    const auto task = *pcaprm::tasks::task_by_name(j.task);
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
    if (p.solved()) {
        const auto v =
            verify_path(task, self_collision::full, p.path, strict_verification_resolution);
        r.verified = v.valid;
        r.verify_checks = v.checks;
    }
    return r;
}

// ---------------------------------------------------------------------------------------------
// Sharding

struct shard {
    std::size_t index = 0, count = 1;
};

[[nodiscard]] inline shard parse_shard(const std::string& s) {
    const auto slash = s.find('/');
    if (slash == std::string::npos) throw std::invalid_argument("--shard must be i/N");
    const std::string i = s.substr(0, slash), n = s.substr(slash + 1);
    for (const auto& part : {i, n})
        if (const auto e = pcaprm::apps::check_count(part, 0, 1'000'000); !e.empty())
            throw std::invalid_argument("--shard " + s + ": " + e);
    shard sh;
    sh.index = std::stoul(i);
    sh.count = std::stoul(n);
    if (sh.count == 0 || sh.index >= sh.count)
        throw std::invalid_argument("--shard i/N needs 0 <= i < N");
    return sh;
}

// Every count-th job starting at index: the jobs of one shard.
[[nodiscard]] inline std::vector<job> select_shard(const std::vector<job>& all, shard sh) {
    std::vector<job> out;
    for (const auto& j : all)
        if (j.index % sh.count == sh.index) out.push_back(j);
    return out;
}

// ---------------------------------------------------------------------------------------------
// Parallel runner with a progress line on stderr

[[nodiscard]] inline std::string format_duration(double s) {
    char buf[32];
    if (!std::isfinite(s)) return "?";
    if (s < 60.0)
        std::snprintf(buf, sizeof buf, "%.1fs", s);
    else if (s < 3600.0)
        std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60,
                      static_cast<int>(s) % 60);
    else
        std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s) / 3600,
                      (static_cast<int>(s) % 3600) / 60);
    return buf;
}

// Runs fn on every job with `threads` workers (each run builds its own checker and planner).
// Results in job order, whatever the thread count.
[[nodiscard]] inline std::vector<record> run_all(const std::vector<job>& jobs, unsigned threads,
                                                 const std::function<record(const job&)>& fn,
                                                 const char* label, bool progress = true) {
    std::vector<record> out(jobs.size());
    std::atomic<std::size_t> next{0}, done{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    const auto t0 = clock_type::now();
    const auto worker = [&] {
        for (;;) {
            const std::size_t i = next.fetch_add(1);
            if (i >= jobs.size()) return;
            try {
                out[i] = fn(jobs[i]);
            } catch (...) {
                std::lock_guard lock(failure_mutex);
                if (!failure) failure = std::current_exception();
                next = jobs.size();
            }
            ++done;
        }
    };
    threads = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(jobs.size())));
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
        pool.emplace_back(worker);
    const bool tty = isatty(STDERR_FILENO) != 0;
    const auto print = [&](bool final) {
        const double el = std::chrono::duration<double>(clock_type::now() - t0).count();
        const std::size_t d = done.load();
        const double eta = d > 0
                               ? el / static_cast<double>(d) * static_cast<double>(jobs.size() - d)
                               : std::nan("");
        std::fprintf(stderr, "%s[%s] %zu/%zu runs, elapsed %s, ETA %s   %s", tty ? "\r" : "", label,
                     d, jobs.size(), format_duration(el).c_str(),
                     final ? "0s" : format_duration(eta).c_str(), tty && !final ? "" : "\n");
        std::fflush(stderr);
    };
    if (progress) {
        auto last = clock_type::now();
        while (done.load() < jobs.size() && !failure) {
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
            const double since = std::chrono::duration<double>(clock_type::now() - last).count();
            if (since >= (tty ? 0.5 : 10.0)) {
                print(false);
                last = clock_type::now();
            }
        }
    }
    for (auto& th : pool)
        th.join();
    if (failure) std::rethrow_exception(failure);
    if (progress) print(true);
    return out;
}

// ---------------------------------------------------------------------------------------------
// Statistics

[[nodiscard]] inline double mean(const std::vector<double>& v) {
    return v.empty() ? std::nan("") : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

[[nodiscard]] inline double quantile(std::vector<double> v, double q) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const double pos = q * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const auto hi = std::min(lo + 1, v.size() - 1);
    const double frac = pos - static_cast<double>(lo);
    if (frac == 0.0 || v[hi] == v[lo]) return v[lo];
    if (std::isinf(v[hi])) return v[hi]; // failed runs counted as infinite times
    return v[lo] + frac * (v[hi] - v[lo]);
}

[[nodiscard]] inline double median(std::vector<double> v) {
    return quantile(std::move(v), 0.5);
}

// ---------------------------------------------------------------------------------------------
// Outputs

[[nodiscard]] inline std::string hostname() {
    char buf[256] = {};
    if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
    return buf;
}

[[nodiscard]] inline std::string now_string() {
    const std::time_t t = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return buf;
}

// Every output folder is checked before the runs start, not found missing after them.
inline void check_outputs(std::initializer_list<std::string> files) {
    for (const auto& f : files)
        if (!f.empty()) pcaprm::apps::check_output_file(f);
}

inline void write_csv(const std::string& file, const std::vector<record>& rs) {
    std::ostringstream f; // written atomically below
    f << "job,task,sampler,profile,settings,run,seed,k_vs,k_ms,max_samples,solved,verified,status,"
         "samples,attempts,free_samples,nodes,edges,motion_checks,motion_config_checks,"
         "collision_checks,pca_set_size,rejected_edges,path_waypoints,path_length,verify_checks,"
         "time_s,collision_time_s\n";
    char buf[640];
    for (const auto& r : rs) {
        std::string settings;
        for (const auto& x : r.j.settings)
            settings += (settings.empty() ? "" : ";") + x;
        std::snprintf(buf, sizeof buf,
                      "%zu,%s,%s,%s,%s,%zu,%llu,%d,%d,%zu,%d,%d,%s,%zu,%zu,%zu,%zu,%zu,%zu,%zu,%zu,"
                      "%zu,%zu,%zu,%.9g,%zu,%.9g,%.9g\n",
                      r.j.index, r.j.task.c_str(), r.j.sampler.c_str(), r.j.profile.c_str(),
                      settings.c_str(), r.j.run, static_cast<unsigned long long>(r.j.seed),
                      r.j.k_vs, r.j.k_ms, r.j.max_samples, r.solved ? 1 : 0, r.verified ? 1 : 0,
                      r.status.c_str(), r.samples, r.attempts, r.free_samples, r.nodes, r.edges,
                      r.motion_checks, r.motion_config_checks, r.collision_checks, r.pca_set_size,
                      r.rejected_edges, r.path_waypoints, r.path_length, r.verify_checks, r.time_s,
                      r.collision_time_s);
        f << buf;
    }
    pcaprm::apps::write_file_atomically(file, f.str());
}

inline void write_json(const std::string& file, const nlohmann::json& config,
                       const std::vector<record>& rs) {
    nlohmann::json j;
    j["config"] = config;
    j["host"] = hostname();
    j["date"] = now_string();
    j["runs"] = nlohmann::json::array();
    for (const auto& r : rs)
        j["runs"].push_back(to_json(r));
    std::ostringstream f; // written atomically below
    f << j.dump(1) << "\n";
    pcaprm::apps::write_file_atomically(file, f.str());
}

// Reads shard outputs; checks that their configs agree (up to the shard) and returns the union
// of their runs in job order, without duplicates.
inline std::vector<record> merge_json(const std::vector<std::string>& files,
                                      nlohmann::json& config) {
    std::map<std::size_t, record> by_job;
    for (std::size_t i = 0; i < files.size(); ++i) {
        std::ifstream f(files[i]);
        if (!f) throw std::runtime_error("cannot read " + files[i]);
        const nlohmann::json j = nlohmann::json::parse(f);
        nlohmann::json c = j.at("config");
        // What may differ between shards of one experiment: the shard, how it was run.
        for (const char* k : {"shard", "threads", "wall_s"})
            c.erase(k);
        if (i == 0)
            config = c;
        else if (c != config)
            throw std::runtime_error(files[i] + " was run with a different configuration than " +
                                     files[0]);
        for (const auto& x : j.at("runs")) {
            record r = from_json(x);
            by_job[r.j.index] = r;
        }
    }
    std::vector<record> out;
    for (auto& [k, r] : by_job)
        out.push_back(std::move(r));
    const std::size_t total = config.value("total_jobs", out.size());
    if (out.size() != total)
        std::fprintf(stderr, "warning: merged %zu of %zu runs (missing shards?)\n", out.size(),
                     total);
    return out;
}

// The OMPL benchmark log (OMPL 1.5 format, read by ompl_benchmark_statistics.py and Planner
// Arena): one experiment per task, one "planner" per group key (sampler, or sampler and grid
// cell), one line per run.
inline void write_ompl_log(const std::string& file, const std::string& experiment,
                           const std::string& setup, std::uint64_t seed,
                           const std::vector<record>& rs,
                           const std::function<std::string(const record&)>& planner_name,
                           double total_time) {
    std::vector<std::string> names;
    std::map<std::string, std::vector<const record*>> groups;
    for (const auto& r : rs) {
        const std::string n = planner_name(r);
        if (!groups.count(n)) names.push_back(n);
        groups[n].push_back(&r);
    }
    std::size_t max_runs = 0;
    for (const auto& [n, g] : groups)
        max_runs = std::max(max_runs, g.size());
    std::ostringstream f; // written atomically below
    f << "OMPL version 1.5.2\n";
    f << "Experiment " << experiment << "\n";
    f << "Running on " << hostname() << "\n";
    f << "Starting at " << now_string() << "\n";
    f << "<<<|\n" << setup << "\n|>>>\n";
    f << "<<<|\n" << std::thread::hardware_concurrency() << " hardware threads\n|>>>\n";
    f << seed << " is the random seed\n";
    f << "inf seconds per run\n"; // the budget is collision-checked samples, not time
    f << "inf MB per run\n";
    f << max_runs << " runs per planner\n";
    f << total_time << " seconds spent to collect the data\n";
    f << "0 enum types\n";
    f << names.size() << " planners\n";
    static const char* props[] = {"time REAL",
                                  "solved BOOLEAN",
                                  "graph states INTEGER",
                                  "graph motions INTEGER",
                                  "solution length REAL",
                                  "solution segments INTEGER",
                                  "collision checked samples INTEGER",
                                  "sampler attempts INTEGER",
                                  "strictly verified BOOLEAN",
                                  "free samples INTEGER",
                                  "collision checks INTEGER",
                                  "motion checks INTEGER",
                                  "motion collision checks INTEGER",
                                  "collision time REAL",
                                  "pca set size INTEGER",
                                  "run INTEGER",
                                  "k vs INTEGER",
                                  "k ms INTEGER"};
    for (const auto& n : names) {
        f << n << "\n0 common properties\n";
        f << std::size(props) << " properties for each run\n";
        for (const char* p : props)
            f << p << "\n";
        f << groups[n].size() << " runs\n";
        for (const record* r : groups[n]) {
            char buf[512];
            std::snprintf(buf, sizeof buf,
                          "%.9g; %d; %zu; %zu; %s; %s; %zu; %zu; %d; %zu; %zu; %zu; %zu; %.9g; "
                          "%zu; %zu; %d; %d; \n",
                          r->time_s, r->solved ? 1 : 0, r->nodes, r->edges,
                          r->solved ? std::to_string(r->path_length).c_str() : "",
                          r->solved ? std::to_string(r->path_waypoints - 1).c_str() : "",
                          r->samples, r->attempts, r->verified ? 1 : 0, r->free_samples,
                          r->collision_checks, r->motion_checks, r->motion_config_checks,
                          r->collision_time_s, r->pca_set_size, r->j.run, r->j.k_vs, r->j.k_ms);
            f << buf;
        }
        f << ".\n";
    }
    pcaprm::apps::write_file_atomically(file, f.str());
}

// "out.log" -> "out.<task>.log" when several tasks share one --ompl-log argument.
[[nodiscard]] inline std::string per_task_file(const std::string& file, const std::string& task,
                                               bool several) {
    if (!several) return file;
    const auto dot = file.rfind('.');
    const auto slash = file.rfind('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        return file + "." + task;
    return file.substr(0, dot) + "." + task + file.substr(dot);
}

[[nodiscard]] inline std::vector<std::string> split(const std::string& s, char sep = ',') {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, sep))
        if (!item.empty()) out.push_back(item);
    return out;
}

} // namespace bench
