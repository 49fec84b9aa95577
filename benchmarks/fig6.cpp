// Fig. 6 of Rosell et al. (Autonomous Robots 2013): success rate of the PCA-based PRM over a
// k_MS x k_VS grid in [1, 20], 29 runs per cell, with a small budget (2,000 collision-checked
// samples for t-object, 10,000 for yellow-can).
//
//   bench_fig6 --grid 1,5,10,15,20 --threads 2 --json fig6.json
//   bench_fig6 --shard 1/8 --json s1.json   ...   bench_fig6 --merge s*.json --json fig6.json
#include <CLI/CLI.hpp>

#include "bench_common.hpp"

#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

namespace {

// "1,5,10-12" -> {1, 5, 10, 11, 12}; every value in [1, 20], ranges ascending.
std::vector<int> parse_grid(const std::string& s) {
    const auto value = [&](const std::string& x) {
        if (const auto e = pcaprm::apps::check_count(x, 1, 20); !e.empty())
            throw std::invalid_argument("--grid " + s + ": " + e);
        return std::stoi(x);
    };
    std::vector<int> g;
    for (const auto& x : bench::split(s)) {
        const auto dash = x.find('-');
        if (dash == std::string::npos) {
            g.push_back(value(x));
            continue;
        }
        const int a = value(x.substr(0, dash)), b = value(x.substr(dash + 1));
        if (a > b) throw std::invalid_argument("--grid " + s + ": range " + x + " is descending");
        for (int i = a; i <= b; ++i)
            g.push_back(i);
    }
    if (g.empty()) throw std::invalid_argument("--grid is empty");
    return g;
}

void print_grid(const std::vector<bench::record>& rs, const nlohmann::json& config) {
    const auto tasks = config.at("tasks").get<std::vector<std::string>>();
    const auto grid = config.at("grid").get<std::vector<int>>();
    const auto sampler = config.at("sampler").get<std::string>();
    const auto profile = config.value("profile", std::string("strict"));
    for (const auto& task : tasks) {
        struct counts {
            int solved = 0, verified = 0, runs = 0;
        };
        std::map<std::pair<int, int>, counts> cell; // (k_ms, k_vs)
        std::size_t budget = 0;
        for (const auto& r : rs) {
            if (r.j.task != task) continue;
            auto& c = cell[{r.j.k_ms, r.j.k_vs}];
            c.solved += r.solved ? 1 : 0;
            c.verified += r.verified ? 1 : 0;
            ++c.runs;
            budget = r.j.max_samples;
        }
        for (const bool strict : {false, true}) {
            std::printf("\n%s, sampler %s, profile %s, max %zu samples: %s [%%], rows k_MS, "
                        "columns k_VS\n",
                        task.c_str(), sampler.c_str(), profile.c_str(), budget,
                        strict ? "solved and collision-free under the strict re-check"
                               : "success rate");
            std::printf("k_MS\\k_VS");
            for (int kv : grid)
                std::printf(" %4d", kv);
            std::printf("\n");
            for (int km : grid) {
                std::printf("%9d", km);
                for (int kv : grid) {
                    const auto it = cell.find({km, kv});
                    if (it == cell.end() || it->second.runs == 0)
                        std::printf(" %4s", "-");
                    else
                        std::printf(" %4.0f",
                                    100.0 * (strict ? it->second.verified : it->second.solved) /
                                        static_cast<double>(it->second.runs));
                }
                std::printf("\n");
            }
        }
    }
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Fig. 6 of Rosell et al. (Autonomous Robots 2013): success over k_MS x k_VS"};
    std::string grid_arg = "1-20", sampler = "pca", profile = "strict";
    bench::experiment_options ex{.runs = 29};
    bench::run_options ro;
    std::vector<std::string> settings;
    std::size_t max_t = 2000, max_can = 10000;
    bench::add_experiment_options(app, ex, "Runs per cell");
    app.add_option("--sampler", sampler, "Sampler in the V_S slot")
        ->check(CLI::IsMember({"pca", "gaussian", "bridge", "growth-region"}))
        ->capture_default_str();
    app.add_option("--profile", profile, "Parameter profile (strict, paper, kautham-2013)")
        ->check(CLI::IsMember({"strict", "paper", "kautham-2013"}))
        ->capture_default_str();
    pcaprm::apps::add_setting_flags(app, settings, {}); // --set only: the grid sets k_VS, k_MS
    app.add_option("--grid", grid_arg, "k values for both axes: list and ranges, e.g. 1,5,10-12")
        ->capture_default_str();
    app.add_option("--max-samples-t-object", max_t,
                   "Budget for t-object tasks (as --set max_samples: 1 to 10^9)")
        ->check(bench::max_samples_check())
        ->capture_default_str();
    app.add_option("--max-samples-yellow-can", max_can,
                   "Budget for yellow-can (as --set max_samples: 1 to 10^9)")
        ->check(bench::max_samples_check())
        ->capture_default_str();
    bench::add_run_options(
        app, ro, "OMPL benchmark log (one planner per grid cell; FILE.<task>.log if several)");
    if (const auto code = bench::parse_command_line(app, argc, argv)) return *code;

    bench::experiment e;
    e.name = "fig6";
    e.make_jobs = [&](nlohmann::json& config) {
        const auto tasks = bench::task_list(ex.tasks);
        const auto grid = parse_grid(grid_arg);
        bench::check_total_runs({ex.runs, tasks.size(), grid.size(), grid.size()},
                                "--runs " + std::to_string(ex.runs) + " x " +
                                    std::to_string(tasks.size()) + " tasks x " +
                                    std::to_string(grid.size()) + "^2 grid cells");
        std::vector<bench::job> all;
        for (std::size_t r = 0; r < ex.runs; ++r)
            for (const auto& t : tasks)
                for (int km : grid)
                    for (int kv : grid)
                        all.push_back(bench::make_job(all.size(), t, sampler, profile, r,
                                                      bench::run_seed(ex.seed, r), settings, kv, km,
                                                      t == "yellow-can" ? max_can : max_t));
        config = {{"tasks", tasks},
                  {"sampler", sampler},
                  {"profile", profile},
                  {"settings", settings},
                  {"grid", grid},
                  {"runs", ex.runs},
                  {"seed", ex.seed},
                  {"max_samples_t_object", max_t},
                  {"max_samples_yellow_can", max_can}};
        return all;
    };
    e.run = [](const bench::job& j) { return bench::run_job(j, true); };
    e.print = print_grid;
    e.ompl_planner = [](const bench::record& r) {
        return "pcaprm_prm_" + r.j.sampler + "_kms" + std::to_string(r.j.k_ms) + "_kvs" +
               std::to_string(r.j.k_vs);
    };
    return bench::run_experiment(e, ro);
}
