// Table 1 of Rosell et al. (Autonomous Robots 2013): for each task and sampler, R planning runs
// with per-run seeds derived from --seed, then mean and median collision-checked samples, success
// rate and mean time of the successful runs, next to the paper's numbers.
//
//   bench_table1 --runs 72 --profiles strict,paper,kautham-2013 --json table1.json --csv t.csv
//   bench_table1 --set neighbours=40 --set baseline=authors_2013 ...   (one-off overrides)
//   bench_table1 --shard 0/4 --json s0.json   ...   bench_table1 --merge s0.json s1.json ...
//
// Each run goes through bench::plan_grasp_timed (pcaprm::apps::plan_grasp with the collision
// checker timed; --untimed calls plan_grasp itself). Records are independent of --threads.
// --k-vs, --k-ms, --max-samples are shortcuts for --set k_vs=..., applied after the profile.
#include <CLI/CLI.hpp>

#include "bench_common.hpp"

#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace {

struct paper_row {
    double mean_samples, success, time_s;
};

// Table 1 of the paper (72 runs; times on the authors' 2013 machine).
std::optional<paper_row> paper(const std::string& task, const std::string& sampler) {
    static const std::map<std::pair<std::string, std::string>, paper_row> t{
        {{"t-object", "pca"}, {1240, 1.00, 43.1}},
        {{"t-object", "gaussian"}, {15740, 0.76, 1558.3}},
        {{"t-object", "bridge"}, {15586, 0.79, 1627.8}},
        {{"yellow-can", "pca"}, {12307, 1.00, 269.9}},
        {{"yellow-can", "gaussian"}, {20778, 0.85, 1264.0}},
        {{"yellow-can", "bridge"}, {21595, 0.76, 1245.5}},
    };
    const auto it = t.find({task, sampler});
    if (it == t.end()) return std::nullopt;
    return it->second;
}

struct summary {
    std::size_t runs = 0, solved = 0, verified = 0;
    double mean_samples = 0, median_samples = 0, p90_samples = 0, mean_attempts = 0,
           median_attempts = 0, mean_time_solved = 0, median_time = 0, median_time_solved = 0,
           collision_share = 0, mean_time = 0;
};

summary summarize(const std::vector<const bench::record*>& rs) {
    summary s;
    std::vector<double> samples, attempts, time_all, time_solved;
    double coll = 0, total = 0;
    for (const auto* r : rs) {
        ++s.runs;
        samples.push_back(static_cast<double>(r->samples));
        attempts.push_back(static_cast<double>(r->attempts));
        time_all.push_back(r->time_s);
        if (r->solved) {
            ++s.solved;
            time_solved.push_back(r->time_s);
        }
        if (r->verified) ++s.verified;
        coll += r->collision_time_s;
        total += r->time_s;
    }
    s.mean_samples = bench::mean(samples);
    s.median_samples = bench::median(samples);
    s.p90_samples = bench::quantile(samples, 0.9);
    s.mean_attempts = bench::mean(attempts);
    s.median_attempts = bench::median(attempts);
    s.mean_time = bench::mean(time_all);
    s.median_time = bench::median(time_all);
    s.mean_time_solved = bench::mean(time_solved);
    s.median_time_solved = bench::median(time_solved);
    s.collision_share = total > 0 ? coll / total : 0.0;
    return s;
}

void print_table(const std::vector<bench::record>& rs, const std::vector<std::string>& profiles,
                 const std::vector<std::string>& tasks, const std::vector<std::string>& samplers,
                 const nlohmann::json& config) {
    std::printf("Table 1 (Rosell et al. 2013): %d runs per cell, --seed %llu\n",
                config.value("runs", 0),
                static_cast<unsigned long long>(config.value("seed", std::uint64_t{0})));
    std::printf("smp = configurations collision-checked by the samplers (the caption's count); "
                "att = sampler attempts (the authors' count);\nok = solved; free = solved and "
                "collision-free under the strict re-check (0.0005 control units, full "
                "self-collision);\ntime = mean over solved runs [s]; coll = share of planning "
                "time in collision checks; PCA/x = ratio of mean samples (smp)\n");
    for (const auto& profile : profiles)
        for (const auto& task : tasks) {
            std::map<std::string, summary> sum;
            int kv = 0, km = 0;
            std::size_t budget = 0;
            for (const auto& s : samplers) {
                std::vector<const bench::record*> g;
                for (const auto& r : rs)
                    if (r.j.profile == profile && r.j.task == task && r.j.sampler == s) {
                        g.push_back(&r);
                        if (s == samplers.front()) {
                            kv = r.j.k_vs;
                            km = r.j.k_ms;
                            budget = r.j.max_samples;
                        }
                    }
                if (!g.empty()) sum[s] = summarize(g);
            }
            if (sum.empty()) continue;
            std::printf("\n%s, profile %s (%s: k_VS %d, k_MS %d, max %zu)\n", task.c_str(),
                        profile.c_str(), samplers.front().c_str(), kv, km, budget);
            std::printf("%-9s | %8s %8s %8s %8s %5s %5s %8s %8s %6s %6s | %8s %5s %7s %6s\n",
                        "sampler", "mean smp", "med smp", "mean att", "med att", "ok", "free",
                        "time(ok)", "med t", "coll", "PCA/x", "paper", "succ", "time", "PCA/x");
            const auto pca = sum.find("pca");
            const auto ppca = paper(task, "pca");
            for (const auto& s : samplers) {
                if (!sum.count(s)) continue;
                const summary& m = sum[s];
                char ratio[16] = "", pratio[16] = "", prow[64] = "";
                if (pca != sum.end() && s != "pca")
                    std::snprintf(ratio, sizeof ratio, "%.3f",
                                  pca->second.mean_samples / m.mean_samples);
                const auto p = paper(task, s);
                if (p) {
                    std::snprintf(prow, sizeof prow, "%8.0f %4.0f%% %7.1f", p->mean_samples,
                                  100.0 * p->success, p->time_s);
                    if (ppca && s != "pca")
                        std::snprintf(pratio, sizeof pratio, "%.3f",
                                      ppca->mean_samples / p->mean_samples);
                } else {
                    std::snprintf(prow, sizeof prow, "%8s %5s %7s", "-", "-", "-");
                }
                const double n = static_cast<double>(m.runs);
                std::printf("%-9s | %8.0f %8.0f %8.0f %8.0f %4.0f%% %4.0f%% %8.4f %8.4f %5.1f%% "
                            "%6s | %s %6s\n",
                            s.c_str(), m.mean_samples, m.median_samples, m.mean_attempts,
                            m.median_attempts, 100.0 * static_cast<double>(m.solved) / n,
                            100.0 * static_cast<double>(m.verified) / n, m.mean_time_solved,
                            m.median_time, 100.0 * m.collision_share, ratio, prow, pratio);
            }
        }
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Table 1 of Rosell et al. (Autonomous Robots 2013) on the TX90 + SAH tasks"};
    std::string samplers_arg = "pca,gaussian,bridge", profiles_arg = "strict";
    bench::experiment_options ex{.runs = 72};
    bench::run_options ro;
    std::vector<std::string> settings; // --set and the named planner flags, in order
    bool untimed = false;
    bench::add_experiment_options(app, ex, "Runs per task and sampler");
    app.add_option("--samplers", samplers_arg,
                   "Comma-separated samplers (pca, gaussian, bridge, growth-region)")
        ->capture_default_str();
    app.add_option("--profiles,--profile", profiles_arg,
                   "Comma-separated parameter profiles (strict, paper, kautham-2013)")
        ->capture_default_str();
    static constexpr std::string_view flags[] = {"--k-vs", "--k-ms", "--max-samples"};
    pcaprm::apps::add_setting_flags(app, settings, flags);
    bench::add_run_options(
        app, ro, "OMPL benchmark log (one file per task: FILE -> FILE.<task>.log if several)");
    app.add_flag("--untimed", untimed,
                 "Call pcaprm::apps::plan_grasp directly (no collision timing)");
    if (const auto code = bench::parse_command_line(app, argc, argv)) return *code;

    bench::experiment e;
    e.name = "table1";
    e.make_jobs = [&](nlohmann::json& config) {
        const auto tasks = bench::task_list(ex.tasks), samplers = bench::split(samplers_arg),
                   profiles = bench::split(profiles_arg);
        for (const auto& s : samplers)
            if (!pcaprm::apps::sampler_kind_from_name(s))
                throw std::invalid_argument("unknown sampler " + s);
        for (const auto& p : profiles)
            if (!pcaprm::apps::grasp_profile_from_name(p))
                throw std::invalid_argument("unknown profile " + p +
                                            " (strict, paper, kautham-2013)");
        bench::check_total_runs({ex.runs, profiles.size(), tasks.size(), samplers.size()},
                                "--runs " + std::to_string(ex.runs) + " x " +
                                    std::to_string(profiles.size()) + " profiles x " +
                                    std::to_string(tasks.size()) + " tasks x " +
                                    std::to_string(samplers.size()) + " samplers");
        // Job order: run-major, so every sampler progresses alike (machine drift, sharding).
        std::vector<bench::job> all;
        for (std::size_t r = 0; r < ex.runs; ++r)
            for (const auto& p : profiles)
                for (const auto& t : tasks)
                    for (const auto& s : samplers)
                        all.push_back(bench::make_job(all.size(), t, s, p, r,
                                                      bench::run_seed(ex.seed, r), settings));
        config = {{"profiles", profiles}, {"tasks", tasks},  {"samplers", samplers},
                  {"runs", ex.runs},      {"seed", ex.seed}, {"settings", settings},
                  {"timed", !untimed}};
        return all;
    };
    e.run = [&](const bench::job& j) { return bench::run_job(j, !untimed); };
    e.print = [](const std::vector<bench::record>& rs, const nlohmann::json& config) {
        print_table(rs, config.at("profiles").get<std::vector<std::string>>(),
                    config.at("tasks").get<std::vector<std::string>>(),
                    config.at("samplers").get<std::vector<std::string>>(), config);
    };
    e.ompl_planner = [](const bench::record& r) {
        return "pcaprm_prm_" + r.j.sampler + "_" + r.j.profile;
    };
    return bench::run_experiment(e, ro);
}
