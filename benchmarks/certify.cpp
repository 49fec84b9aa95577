// bench_certify: the certified re-check of a returned path against today's sampled one, side by
// side on the same path in one run (docs/benchmarks.md, "Certified motions").
//
//   bench_certify --tasks t-object,yellow-can --runs 72            the TX90 + SAH, profile strict
//   bench_certify --problems data/mbm/panda --runs 1               URDF scene files (a folder or
//                                                                  files, comma-separated)
//
// Per run: plan (PCA in the V_S slot, the profile's or the robot's defaults and the scene's
// settings), then on a fresh FCL checker of the scene (every self pair): the sampled re-check
// (every waypoint, every segment at the strict resolution: 0.0005 controls, 0.001 rad) and the
// certified check (collision/certified_motion.hpp), each timed; --repeat times each, alternating,
// the median kept. One line per run and the medians per task or class.
#include <CLI/CLI.hpp>

#include <pcaprm/apps/grasp.hpp>
#include <pcaprm/apps/grasp_profiles.hpp>
#include <pcaprm/apps/packages/urdf/package.hpp>
#include <pcaprm/apps/robot_planning.hpp>
#include <pcaprm/apps/settings.hpp>
#include <pcaprm/apps/task_files.hpp>
#include <pcaprm/collision/certified_motion.hpp>

#include "seeds.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

using clock_type = std::chrono::steady_clock;

struct row {
    std::string group, name;
    bool solved = false, sampled_ok = false, certified = false;
    std::size_t sampled_checks = 0, queries = 0, configurations = 0;
    double sampled_s = 0.0, certified_s = 0.0, plan_s = 0.0, length = 0.0;
    double certified_nospheres_s = 0.0; // the certified check without the sphere tier
    std::string verdict;
};

template <class F>
double median_time(int repeat, F&& f) {
    std::vector<double> t;
    for (int k = 0; k < repeat; ++k) {
        const auto t0 = clock_type::now();
        f();
        t.push_back(std::chrono::duration<double>(clock_type::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

template <class Space, class Checker, class Cert, class Path>
void compare(row& r, const Space& space, Checker& checker, Cert& cert, Cert& cert_off,
             const Path& path, double resolution, int repeat) {
    pcaprm::path_verification v;
    pcaprm::collision::path_certificate c;
    std::vector<double> ts, tc, to;
    for (int k = 0; k < repeat; ++k) { // alternating, so all see the same machine
        auto t0 = clock_type::now();
        v = pcaprm::verify_path(space, checker, path, resolution);
        ts.push_back(std::chrono::duration<double>(clock_type::now() - t0).count());
        t0 = clock_type::now();
        c = pcaprm::collision::certify_path(cert, path);
        tc.push_back(std::chrono::duration<double>(clock_type::now() - t0).count());
        t0 = clock_type::now();
        (void)pcaprm::collision::certify_path(cert_off, path);
        to.push_back(std::chrono::duration<double>(clock_type::now() - t0).count());
    }
    std::sort(ts.begin(), ts.end());
    std::sort(tc.begin(), tc.end());
    std::sort(to.begin(), to.end());
    r.certified_nospheres_s = to[to.size() / 2];
    r.sampled_ok = v.valid;
    r.sampled_checks = v.checks;
    r.sampled_s = ts[ts.size() / 2];
    r.certified = c.certified();
    r.queries = c.queries;
    r.configurations = c.configurations;
    r.certified_s = tc[tc.size() / 2];
    r.verdict = pcaprm::collision::to_string(c.status);
    if (std::getenv("PCAPRM_SEGMENTS")) // per segment: its length, the ends' clearance, the work
        for (std::size_t i = 0; i + 1 < path.size(); ++i) {
            const auto m = cert.certify(path[i], path[i + 1]);
            std::printf("   segment %zu: length %.4f, clearance %.4f -> %.4f m, %zu queries, %zu "
                        "configurations, %s\n",
                        i, (path[i + 1] - path[i]).norm(), checker.clearance(path[i]),
                        checker.clearance(path[i + 1]), m.queries, m.configurations,
                        pcaprm::collision::to_string(m.status));
        }
    if (std::getenv("PCAPRM_PAIR_COUNTS")) {
        cert.enable_pair_counts();
        (void)pcaprm::collision::certify_path(cert, path);
        std::vector<std::pair<std::size_t, std::size_t>> top;
        for (std::size_t p = 0; p < cert.pair_counts().size(); ++p)
            top.push_back({cert.pair_counts()[p], p});
        std::sort(top.rbegin(), top.rend());
        for (std::size_t k = 0; k < 8 && k < top.size(); ++k)
            std::printf("   %zu %s\n", top[k].first, cert.pair_name(top[k].second).c_str());
    }
    if (c.status == pcaprm::collision::motion_status::collision && !c.waypoint) {
        // The configuration the certificate names, on the sampled re-check's checker.
        const auto q = space.interpolate(path[c.index], path[c.index + 1], c.t);
        r.verdict += checker.is_valid(q) ? " [checker: free there]" : " [checker: collides there]";
    }
    if (!c.certified())
        r.verdict += " segment " + std::to_string(c.index) + " t " + std::to_string(c.t) + " " +
                     c.body + " / " + c.other + (c.reason.empty() ? "" : " (" + c.reason + ")");
}

void print_row(const row& r, int width) {
    std::printf("%-*s solved %d sampled %d (%zu checks, %.3f ms) certified %d (%zu queries, %zu "
                "configurations, %.3f ms; without the sphere tier %.3f ms) %s\n",
                width, r.name.c_str(), r.solved, r.sampled_ok, r.sampled_checks, 1e3 * r.sampled_s,
                r.certified, r.queries, r.configurations, 1e3 * r.certified_s,
                1e3 * r.certified_nospheres_s, r.verdict.c_str());
}

double med(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    using namespace pcaprm::apps;
    CLI::App app{"bench_certify: the certified re-check against the sampled one"};
    std::string tasks, problems, profile = "strict";
    std::size_t runs = 1;
    std::uint64_t seed = 1;
    int repeat = 3;
    std::size_t smooth = 0;
    app.add_option("--tasks", tasks, "TX90 + SAH tasks (comma-separated)");
    app.add_option("--problems", problems, "URDF scene files or folders (comma-separated)");
    app.add_option("--profile", profile, "TX90 + SAH profile")->capture_default_str();
    app.add_option("--runs", runs, "Runs per task or problem")->capture_default_str();
    app.add_option("--seed", seed, "Base seed")->capture_default_str();
    app.add_option("--repeat", repeat, "Timings per check (median)")->capture_default_str();
    app.add_option("--smooth", smooth, "URDF scenes: shortcutting tries before the checks")
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    std::vector<row> rows;
    const auto split = [](const std::string& s) {
        std::vector<std::string> out;
        std::size_t b = 0;
        while (b <= s.size() && !s.empty()) {
            const auto e = s.find(',', b);
            out.push_back(s.substr(b, e == std::string::npos ? std::string::npos : e - b));
            if (e == std::string::npos) break;
            b = e + 1;
        }
        return out;
    };
    for (const auto& name : split(tasks)) {
        const auto scene = load_task_scene(name);
        const auto prof = grasp_profile_from_name(profile);
        if (!prof) {
            std::fprintf(stderr, "unknown profile %s\n", profile.c_str());
            return 2;
        }
        const auto opt = profile_options(*prof, scene, sampler_kind::pca);
        const auto space = pcaprm::box_space<dimension>::unit_cube();
        for (std::size_t run = 0; run < runs; ++run) {
            row r;
            r.group = name;
            r.name = name + "#" + std::to_string(run);
            std::mt19937_64 rng(bench::run_seed(seed, run));
            const auto res = plan_grasp(scene.task, sampler_kind::pca, rng, opt);
            r.plan_s = res.time_s;
            r.solved = res.solved();
            if (r.solved) {
                auto checker = make_tx90_sah_checker(scene.task, self_collision::full);
                pcaprm::collision::motion_certifier cert(
                    make_tx90_sah_checker(scene.task, self_collision::full));
                auto off = make_tx90_sah_checker(scene.task, self_collision::full);
                off.set_sphere_tier(false);
                pcaprm::collision::motion_certifier cert_off(off);
                r.length = path_length(res.path);
                compare(r, space, checker, cert, cert_off, res.path, strict_verification_resolution,
                        repeat);
            }
            print_row(r, 22);
            std::fflush(stdout);
            rows.push_back(r);
        }
    }
    std::vector<std::string> files;
    for (const auto& p : split(problems)) {
        if (std::filesystem::is_directory(p)) {
            std::vector<std::string> in;
            for (const auto& e : std::filesystem::directory_iterator(p))
                if (e.path().extension() == ".json") in.push_back(e.path().string());
            std::sort(in.begin(), in.end());
            files.insert(files.end(), in.begin(), in.end());
        } else {
            files.push_back(p);
        }
    }
    for (const auto& file : files) {
        const auto scene = load_scene(file);
        if (!scene.urdf) continue;
        const auto task = load_robot_task(scene);
        const auto opt = urdf_package::options_for(scene, {}); // the one merge
        const auto space = robot_space(*task.robot);
        std::string group = std::filesystem::path(file).stem().string();
        if (const auto dash = group.rfind('-'); dash != std::string::npos)
            group = group.substr(0, dash);
        for (std::size_t run = 0; run < runs; ++run) {
            row r;
            r.group = group;
            r.name = std::filesystem::path(file).stem().string() + "#" + std::to_string(run);
            std::mt19937_64 rng(bench::run_seed(seed, run));
            auto pc = make_robot_task_checker(task, opt.narrow);
            const auto res = plan_robot(pc, task, sampler_kind::pca, rng, opt);
            r.plan_s = res.time_s;
            r.solved = res.solved();
            if (r.solved) {
                auto path = res.path;
                if (smooth > 0) shortcut_robot_path(task, path, opt.prm.resolution, smooth, rng);
                auto checker = make_robot_task_checker(task, pcaprm::collision::narrow_phase::fcl);
                pcaprm::collision::motion_certifier cert(
                    make_robot_task_checker(task, pcaprm::collision::narrow_phase::fcl));
                auto off = make_robot_task_checker(task, pcaprm::collision::narrow_phase::fcl);
                off.set_sphere_tier(false);
                pcaprm::collision::motion_certifier cert_off(off);
                r.length = pcaprm::path_length(space, path);
                compare(r, space, checker, cert, cert_off, path, 0.001, repeat);
            }
            print_row(r, 28);
            std::fflush(stdout);
            rows.push_back(r);
        }
    }
    std::map<std::string, std::vector<const row*>> groups;
    for (const auto& r : rows)
        if (r.solved) groups[r.group].push_back(&r);
    std::printf("\n| group | paths | sampled ok | certified | median sampled checks | median "
                "queries | median configurations | median sampled ms | median certified ms | "
                "ratio of medians | certified ms without the sphere tier |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const auto& [g, rs] : groups) {
        std::vector<double> sc, q, cf, st, ct, co;
        std::size_t ok = 0, cert = 0;
        for (const row* r : rs) {
            ok += r->sampled_ok;
            cert += r->certified;
            sc.push_back(static_cast<double>(r->sampled_checks));
            q.push_back(static_cast<double>(r->queries));
            cf.push_back(static_cast<double>(r->configurations));
            st.push_back(1e3 * r->sampled_s);
            ct.push_back(1e3 * r->certified_s);
            co.push_back(1e3 * r->certified_nospheres_s);
        }
        std::printf("| %s | %zu | %zu | %zu | %.0f | %.0f | %.0f | %.3f | %.3f | %.3f | %.3f |\n",
                    g.c_str(), rs.size(), ok, cert, med(sc), med(q), med(cf), med(st), med(ct),
                    med(st) > 0 ? med(ct) / med(st) : 0.0, med(co));
    }
    return 0;
}
