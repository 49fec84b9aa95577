#pragma once
// The benchmarks' generic machinery, for any job and record type: deterministic per-run seeds,
// a thread pool with a progress line, --shard i/N, per-run records as CSV / JSON, the OMPL
// benchmark log, and merging shard outputs. bench_common.hpp adds the TX90 + SAH jobs (Table 1,
// Fig. 6, the OMPL peers); mbm.cpp its MotionBenchMaker jobs.
//
// A Job has `index` (its position in the full, unsharded list); a Record has `j` (its Job, with
// `index` and `task`), `solved` and `time_s`, and a for_each_field(record, f) found by ADL that
// lists its fields once: f(name, value, ompl_property).
//
// Determinism: a run's result depends only on its job (and the seed in it), so the records are
// identical for every --threads and --shard.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <pcaprm/apps/atomic_file.hpp>
#include <pcaprm/apps/cli.hpp>
#include <pcaprm/validity/timed_checker.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <exception>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include <unistd.h>

#include "seeds.hpp"

namespace bench {

using clock_type = std::chrono::steady_clock;

// Seeds: splitmix64 and run_seed are in seeds.hpp.

// log's properties are written from this list. f(name, value, ompl) with `ompl` the property name
// in the OMPL benchmark log (nullptr: not in the log). R is record or const record.
struct ompl_property {
    const char* name = nullptr;
    bool solved_only = false; // empty in the log for unsolved runs (OMPL's convention)
    bool segments = false;    // waypoints, written as segments (waypoints - 1)
};

template <class T>
[[nodiscard]] std::string field_text(const T& v) {
    if constexpr (std::is_same_v<T, bool>) {
        return v ? "1" : "0";
    } else if constexpr (std::is_same_v<T, std::string>) {
        return v;
    } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
        std::string out;
        for (const auto& x : v)
            out += (out.empty() ? "" : ";") + x;
        return out;
    } else if constexpr (std::is_floating_point_v<T>) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.9g", v);
        return buf;
    } else {
        static_assert(std::is_integral_v<T>, "a record field is a flag, count, real or text");
        return std::to_string(v);
    }
}

template <class T>
[[nodiscard]] constexpr const char* ompl_type() noexcept {
    if constexpr (std::is_same_v<T, bool>)
        return "BOOLEAN";
    else if constexpr (std::is_floating_point_v<T>)
        return "REAL";
    else
        return "INTEGER";
}

// The timed checker of the library (validity/timed_checker.hpp).
using pcaprm::timed_checker;

// A record as JSON and back, field by field (for_each_field).
template <class Record>
[[nodiscard]] nlohmann::json to_json(const Record& r) {
    nlohmann::json j = nlohmann::json::object();
    for_each_field(r, [&](const char* name, const auto& v, ompl_property) { j[name] = v; });
    return j;
}

template <class Record>
[[nodiscard]] Record record_from_json(const nlohmann::json& x) {
    Record r;
    for_each_field(r, [&](const char* name, auto& v, ompl_property) {
        v = x.at(name).template get<std::remove_cvref_t<decltype(v)>>();
    });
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
template <class Job>
[[nodiscard]] std::vector<Job> select_shard(const std::vector<Job>& all, shard sh) {
    std::vector<Job> out;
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
template <class Record, class Job>
[[nodiscard]] std::vector<Record> run_all(const std::vector<Job>& jobs, unsigned threads,
                                          const std::function<Record(const Job&)>& fn,
                                          const char* label, bool progress = true) {
    std::vector<Record> out(jobs.size());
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

template <class Record>
void write_csv(const std::string& file, const std::vector<Record>& rs) {
    std::ostringstream f; // written atomically below
    const char* sep = "";
    const Record none{};
    for_each_field(none, [&](const char* name, const auto&, ompl_property) {
        f << sep << name;
        sep = ",";
    });
    f << "\n";
    for (const auto& r : rs) {
        sep = "";
        for_each_field(r, [&](const char*, const auto& v, ompl_property) {
            f << sep << field_text(v);
            sep = ",";
        });
        f << "\n";
    }
    pcaprm::apps::write_file_atomically(file, f.str());
}

template <class Record>
void write_json(const std::string& file, const nlohmann::json& config,
                const std::vector<Record>& rs) {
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
template <class Record>
std::vector<Record> merge_json(const std::vector<std::string>& files, nlohmann::json& config) {
    std::map<std::size_t, Record> by_job;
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
            Record r = record_from_json<Record>(x);
            by_job[r.j.index] = r;
        }
    }
    std::vector<Record> out;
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
template <class Record>
void write_ompl_log(const std::string& file, const std::string& experiment,
                    const std::string& setup, std::uint64_t seed, const std::vector<Record>& rs,
                    const std::function<std::string(const Record&)>& planner_name,
                    double total_time, double time_budget = INFINITY) {
    std::vector<std::string> names;
    std::map<std::string, std::vector<const Record*>> groups;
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
    f << time_budget << " seconds per run\n"; // inf: the budget is samples, not time
    f << "inf MB per run\n";
    f << max_runs << " runs per planner\n";
    f << total_time << " seconds spent to collect the data\n";
    f << "0 enum types\n";
    f << names.size() << " planners\n";
    std::vector<std::string> props;
    const Record none{};
    for_each_field(none, [&](const char*, const auto& v, ompl_property p) {
        if (p.name)
            props.push_back(std::string(p.name) + " " +
                            ompl_type<std::remove_cvref_t<decltype(v)>>());
    });
    for (const auto& n : names) {
        f << n << "\n0 common properties\n";
        f << props.size() << " properties for each run\n";
        for (const auto& p : props)
            f << p << "\n";
        f << groups[n].size() << " runs\n";
        for (const Record* r : groups[n]) {
            for_each_field(*r, [&](const char*, const auto& v, ompl_property p) {
                if (!p.name) return;
                if (p.solved_only && !r->solved)
                    f << "; ";
                else if constexpr (std::is_integral_v<std::remove_cvref_t<decltype(v)>>)
                    f << field_text(p.segments && v > 0 ? v - 1 : v) << "; ";
                else
                    f << field_text(v) << "; ";
            });
            f << "\n";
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

struct run_options {
    unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::string shard = "0/1", csv, json, ompl_log;
    std::vector<std::string> merge;
    bool quiet = false;
};

inline void add_run_options(CLI::App& app, run_options& o, const char* ompl_log_help) {
    app.add_option("--threads", o.threads, "Worker threads")
        ->check(pcaprm::apps::count_in(1, 1024))
        ->capture_default_str();
    app.add_option("--shard", o.shard, "Run only jobs j with j % N == i")->capture_default_str();
    // An empty output name is refused (it used to write nothing, silently).
    const CLI::Validator named(
        [](std::string& s) {
            return s.empty() ? std::string("the output file name is empty") : "";
        },
        "FILE");
    app.add_option("--csv", o.csv, "Per-run records as CSV")->check(named);
    app.add_option("--json", o.json, "Per-run records and the configuration as JSON")->check(named);
    app.add_option("--ompl-log", o.ompl_log, ompl_log_help)->check(named);
    app.add_option("--merge", o.merge, "Merge these JSON outputs of shards instead of running")
        ->expected(1, -1);
    app.add_flag("--quiet", o.quiet, "No progress line");
}

// Parses the command line; the exit code when the program must stop there (--help: 0, bad
// arguments: 2, as every program here).
[[nodiscard]] inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::Success&) { // --list-settings (CallForHelp is a Success too)
        return 0;
    } catch (const CLI::ParseError& e) {
        (void)app.exit(e);
        return 2;
    }
    return std::nullopt;
}

// The tasks of --tasks, each checked.
template <class Job, class Record>
struct basic_experiment {
    std::string name; // "table1": the progress label, "pcaprm_<name>_<task>" in the OMPL log
    // Every job of the experiment (unsharded, in run-major order); records its parameters in
    // config, which must have "tasks" and "seed" (and "time" for a time budget per run).
    std::function<std::vector<Job>(nlohmann::json& config)> make_jobs;
    std::function<Record(const Job&)> run;
    std::function<void(const std::vector<Record>&, const nlohmann::json&)> print;
    std::function<std::string(const Record&)> ompl_planner; // a record's planner in the OMPL log
};

// Runs the experiment (or merges shard outputs), prints its table, writes the outputs. Returns the
// exit code: 0, or 2 after an error message.
template <class Job, class Record>
[[nodiscard]] int run_experiment(const basic_experiment<Job, Record>& e, const run_options& o) {
    try {
        // Not one file twice, not a --merge input (docs/errors.md, "Output files").
        std::vector<pcaprm::apps::file_argument> outputs, inputs;
        for (const auto& [flag, file] : {std::pair{"--csv", &o.csv}, std::pair{"--json", &o.json},
                                         std::pair{"--ompl-log", &o.ompl_log}})
            if (!file->empty()) outputs.push_back({flag, *file});
        for (const auto& m : o.merge)
            inputs.push_back({"--merge", m});
        pcaprm::apps::check_distinct_outputs(outputs, inputs);
        check_outputs({o.csv, o.json, o.ompl_log});
        nlohmann::json config;
        std::vector<Record> records;
        double wall = 0.0;
        if (!o.merge.empty()) {
            records = merge_json<Record>(o.merge, config);
        } else {
            const auto sh = parse_shard(o.shard);
            const auto all = e.make_jobs(config);
            config["experiment"] = e.name;
            config["total_jobs"] = all.size();
            const auto t0 = clock_type::now();
            records = run_all<Record, Job>(select_shard(all, sh), o.threads, e.run, e.name.c_str(),
                                           !o.quiet);
            wall = std::chrono::duration<double>(clock_type::now() - t0).count();
            config["threads"] = o.threads;
            config["shard"] = o.shard;
            std::fprintf(stderr, "%zu runs in %.1f s wall on %u threads\n", records.size(), wall,
                         o.threads);
        }
        e.print(records, config);
        if (!o.csv.empty()) write_csv(o.csv, records);
        if (!o.json.empty()) {
            nlohmann::json c = config;
            c["wall_s"] = wall;
            write_json(o.json, c, records);
        }
        if (!o.ompl_log.empty()) {
            const auto tasks = config.at("tasks").get<std::vector<std::string>>();
            const double budget = config.value("time", static_cast<double>(INFINITY));
            for (const auto& t : tasks) {
                std::vector<Record> rt;
                double total = 0;
                for (const auto& r : records)
                    if (r.j.task == t) {
                        rt.push_back(r);
                        total += r.time_s;
                    }
                write_ompl_log(per_task_file(o.ompl_log, t, tasks.size() > 1),
                               "pcaprm_" + e.name + "_" + t, config.dump(),
                               config.value("seed", std::uint64_t{1}), rt, e.ompl_planner, total,
                               budget);
            }
        }
    } catch (const std::exception& ex) {
        std::cerr << "error: " << ex.what() << "\n";
        return 2;
    }
    return 0;
}

} // namespace bench
