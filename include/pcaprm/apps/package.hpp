#pragma once
// Robot packages: what one robot brings to the one planning stack of the programs. A package is
// a type with static members (no object, no virtual call); the stack above it (one problem
// type, one plan / check / shortcut, the one planning program of apps/program.hpp) is written
// once for every package:
//
//   auto p = P::load(scene, flags, sampler_kind::pca, settings);   // problem<P>
//   auto checker = make_checker(p);
//   auto r = plan(checker, p, sampler_kind::pca, rng);
//   shortcut(p, r.path, 100, rng);
//   auto v = check_path(p, r.path);       // the strict check: certified, or sampled
//
// The shipped packages are apps/packages/tx90_sah.hpp (the flagship: a scene "model": "tx90-sah"
// or a task file of data/tasks) and apps/packages/urdf.hpp (any URDF + SRDF robot: "robot":
// {"urdf": ...}); apps/packages.hpp lists them, and the programs plan every scene file one of
// them reads. A third robot is one more package and one more entry in that list
// (docs/robots.md, "A third robot").
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "pcaprm/apps/atomic_file.hpp"
#include "pcaprm/apps/plan.hpp"
#include "pcaprm/apps/scene_file.hpp"
#include "pcaprm/apps/view_file.hpp"
#include "pcaprm/planner/path_tools.hpp"
#include "pcaprm/planner/result.hpp"

namespace pcaprm::apps {

// What a program's command line says beside the settings, for the package to take or refuse by
// name (a profile it does not have, a flag that is another robot's).
struct program_flags {
    std::optional<std::string> profile;        // --profile
    std::optional<std::string> self_collision; // --self-collision
};

// One planning problem of a package's robot: the task (robot, obstacles, start, goal, the
// scene's allowed pairs) and the settings, merged once (the package's profile, then the scene
// file's planner section, then --set and the shortcut flags) and validated.
template <class P>
struct problem {
    typename P::task task;
    typename P::options options;
    std::string profile; // the profile's name ("defaults" for a package without profiles)
};

// The run a program reports, for the package's path file, view file and lines.
struct run_info {
    std::string sampler;
    std::uint64_t seed = 0;
    bool verified = false; // the returned path passed the strict check (the view file says so)
};

// A robot package P. Its types: task (with name, init, goal and obstacles members), options
// (with prm and verification members), configuration, checker (its planner's checker, with
// is_valid and closest), trace (what a query leaves for a viewer). Its static members:
//   name                                 the package's name ("tx90-sah", "urdf")
//   reads(scene)                         whether a scene file's robot is this package's
//   load(scene, flags, kind, settings)   the problem, settings merged and validated
//   make_checker(problem)                the planner's checker of the problem's scene
//   plan(checker, problem, kind, rng, trace)   one query of the region PRM
//   check(problem, path)                 the strict check of a returned path, on a fresh checker
//   shortcut(problem, path, tries, rng)  random shortcutting (returns the shortcuts applied)
//   length(problem, path)                the path's length in the planner's metric
// and what the programs print and write: run_line (the run, one line), check_words (how check
// checks, for the lines), body_word ("robot body"), read_path (a --verify file), path_file
// (--out). A package may also have (package_* below fill in what it lacks):
//   model        the scene files' "robot": {"model": ...} it reads (the reader keeps that robot
//                object and query as written in scene_file::robot and ::query)
//   robot_name(problem), describe(problem) (lines before planning), warnings(problem),
//   json_fields(problem, j) (its fields of the JSON line), inputs(scene, problem) (the files its
//   robot pulls in, which no output may name), view(problem, run, result, path, trace, step)
//   (the viewer file; without it --viewer-out is refused).
template <class P>
concept robot_package = requires(const scene_file& s, const program_flags& f, sampler_kind k,
                                 const std::vector<std::string>& settings, const problem<P>& p,
                                 typename P::checker& checker,
                                 std::vector<typename P::configuration>& path, std::mt19937_64& rng,
                                 typename P::trace* trace, const run_info& run) {
    { P::name } -> std::convertible_to<std::string_view>;
    { P::reads(s) } -> std::same_as<bool>;
    { P::load(s, f, k, settings) } -> std::same_as<problem<P>>;
    { P::make_checker(p) } -> std::same_as<typename P::checker>;
    { P::plan(checker, p, k, rng, trace) } -> std::same_as<plan_result<typename P::configuration>>;
    { P::check(p, std::as_const(path)) } -> std::same_as<path_verification>;
    { P::shortcut(p, path, std::size_t{}, rng) } -> std::same_as<std::size_t>;
    { P::length(p, std::as_const(path)) } -> std::same_as<double>;
    { P::run_line(p, run) } -> std::convertible_to<std::string>;
    { P::check_words(p) } -> std::convertible_to<std::string>;
    { P::body_word } -> std::convertible_to<std::string_view>;
    { P::read_path(std::string{}, p) } -> std::same_as<std::vector<typename P::configuration>>;
    {
        P::path_file(p, std::as_const(path), run, path_verification{}, 0.0)
        } -> std::same_as<nlohmann::json>;
    { checker.is_valid(p.task.init) } -> std::convertible_to<bool>;
    { p.task.name } -> std::convertible_to<std::string>;
    { p.options.verification } -> std::convertible_to<path_check>;
};

// A package with a view file.
template <class P>
concept viewable_package = robot_package<P> &&
    requires(const problem<P>& p, const run_info& run,
             const plan_result<typename P::configuration>& result,
             const std::vector<typename P::configuration>& path, const typename P::trace* trace) {
    { P::view(p, run, result, path, trace, 0.01) } -> std::same_as<nlohmann::json>;
};

// What a package may leave out, filled in.
template <robot_package P>
[[nodiscard]] std::string package_robot_name(const problem<P>& p) {
    if constexpr (requires { P::robot_name(p); })
        return P::robot_name(p);
    else
        return std::string(P::name);
}
template <robot_package P>
[[nodiscard]] std::string package_describe(const problem<P>& p) {
    if constexpr (requires { P::describe(p); })
        return P::describe(p);
    else
        return {};
}
template <robot_package P>
[[nodiscard]] std::vector<std::string> package_warnings(const problem<P>& p) {
    if constexpr (requires { P::warnings(p); })
        return P::warnings(p);
    else
        return {};
}
template <robot_package P>
void package_json_fields(const problem<P>& p, nlohmann::json& j) {
    if constexpr (requires { P::json_fields(p, j); }) P::json_fields(p, j);
}
template <robot_package P>
[[nodiscard]] std::vector<file_argument> package_inputs(const scene_file& s, const problem<P>& p) {
    if constexpr (requires { P::inputs(s, p); })
        return P::inputs(s, p);
    else
        return {};
}

// The "model" names of Ps that have one (what the scene reader accepts beside tx90-sah and
// URDF robots: parse_scene's `models`).
template <robot_package... Ps>
[[nodiscard]] std::vector<std::string_view> package_models() {
    std::vector<std::string_view> out;
    (
        [&] {
            if constexpr (requires { Ps::model; }) out.push_back(Ps::model);
        }(),
        ...);
    return out;
}

// The planner's checker of the problem's scene (its narrow phase and self-collision level).
template <robot_package P>
[[nodiscard]] typename P::checker make_checker(const problem<P>& p) {
    return P::make_checker(p);
}

// One query of the region PRM on the problem, the strategy `kind` in the V_S slot, drawing from
// rng only; with `trace`, the roadmap and V_S are recorded too (the run is the same).
template <robot_package P, class Checker, random_engine Rng>
[[nodiscard]] plan_result<typename P::configuration> plan(Checker& checker, const problem<P>& p,
                                                          sampler_kind kind, Rng& rng,
                                                          typename P::trace* trace = nullptr) {
    return P::plan(checker, p, kind, rng, trace);
}

// The strict check of a path on a fresh checker of the problem (FCL's exact tests, every self
// pair the robot checks): certified, or sampled at the package's strict resolution
// (options.verification).
template <robot_package P>
[[nodiscard]] path_verification check_path(const problem<P>& p,
                                           const std::vector<typename P::configuration>& path) {
    return P::check(p, path);
}

// Random shortcutting of a path on a fresh checker of the problem; returns the shortcuts made.
template <robot_package P, random_engine Rng>
std::size_t shortcut(const problem<P>& p, std::vector<typename P::configuration>& path,
                     std::size_t tries, Rng& rng) {
    return P::shortcut(p, path, tries, rng);
}

// Calls f.template operator()<P>() for the first package of Ps that reads the scene and returns
// its result (a value type: the programs' exit code); throws
// pcaprm::error (invalid_parameter) naming the file and the packages when none does.
template <robot_package... Ps, class F>
decltype(auto) with_package(const scene_file& s, F&& f) {
    using R = decltype(f.template operator()<std::tuple_element_t<0, std::tuple<Ps...>>>());
    R out{};
    const bool found = ((Ps::reads(s) ? (out = f.template operator()<Ps>(), true) : false) || ...);
    if (!found) {
        std::string names;
        ((names += (names.empty() ? "" : ", ") + std::string(Ps::name)), ...);
        throw error(errc::invalid_parameter,
                    s.file + ": /robot: no robot package reads this robot (packages: " + names +
                        ")");
    }
    return out;
}

} // namespace pcaprm::apps
