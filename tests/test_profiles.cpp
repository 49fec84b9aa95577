// The parameter profiles of the hand-arm planner (pcaprm/apps/grasp_profiles.hpp), the settings
// registry they are made of (pcaprm/apps/settings.hpp: parsing, ranges, the members each entry
// applies to, the shortcut flags, docs/settings.md), the Kautham emulation pieces (joint-radian
// metric, self-colliding hand redraws) and the strict re-check that every profile's paths get.
#include <doctest/doctest.h>

#include <CLI/CLI.hpp>

#include <pcaprm/apps/grasp_cli.hpp>
#include <pcaprm/apps/grasp_profiles.hpp>
#include <pcaprm/apps/settings.hpp>
#include <pcaprm/apps/task_files.hpp>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace pcaprm::robots;
using namespace pcaprm::apps;
using pcaprm::region_prm_options;
using pcaprm::setting_info;
using pcaprm::setting_type;
using configuration = tx90_sah::configuration;

namespace {
pcaprm::tasks::task task(const char* name) {
    return pcaprm::apps::load_task(name);
}
scene_file scene(const char* name) {
    return pcaprm::apps::load_task_scene(name);
}

// Every registry key of o as text, by key.
template <class Options>
std::map<std::string, std::string> setting_values(const Options& o) {
    std::map<std::string, std::string> out;
    for_each_setting<Options>(
        [&](const auto& e) { out[std::string(e.info.key)] = format_setting(e, o); });
    return out;
}

// The message of what f throws (pcaprm::error or a CLI11 parse error), "" if nothing.
template <class F>
std::string thrown(F&& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return {};
}

// tx90_sah_grasp's flags on a CLI11 app: the settings they collect, or the error text.
std::string parse_flags(std::vector<std::string> args,
                        std::vector<std::string>* settings = nullptr) {
    CLI::App app;
    std::vector<std::string> collected;
    add_setting_flags(app, collected);
    std::reverse(args.begin(), args.end()); // CLI11 parses a reversed vector
    try {
        app.parse(args);
    } catch (const CLI::ParseError& e) {
        return e.what();
    }
    if (settings) *settings = collected;
    return {};
}
} // namespace

TEST_CASE("profiles: names round-trip, the table holds the sources' values") {
    for (auto n : grasp_profile_names)
        CHECK(to_string(*grasp_profile_from_name(n)) == n);
    CHECK_FALSE(grasp_profile_from_name("fast"));

    const auto t = scene("t-object"), yc = scene("yellow-can");
    // paper: the text's values, nothing the text does not describe, strict checking.
    for (const auto& tk : {t, yc}) {
        const auto o = profile_options(grasp_profile::paper, tk, sampler_kind::pca);
        CHECK(o.prm.delta_r == 0.150);
        CHECK(o.prm.delta_i == 0.050);
        CHECK(o.prm.k_vs == 10);
        CHECK(o.prm.k_ms == 1);
        CHECK(o.prm.max_samples == 40000);
        CHECK(o.prm.interpolated_samples == 0);
        CHECK(o.prm.connect_query_probability == 0.0);
        CHECK(o.prm.resolution == 0.005);
        CHECK(o.prm.verify_factor == 10.0);
        CHECK(o.prm.edges == pcaprm::edge_evaluation::eager); // the paper's PRM
        CHECK(o.metric == edge_metric::controls);
        CHECK(o.level == self_collision::full);
    }
    // strict: eq. 7 baselines, checks as the budget, strict edges.
    const auto s = profile_options(grasp_profile::strict, yc, sampler_kind::gaussian);
    CHECK(s.baseline == pcaprm::baseline_region::component_ball);
    CHECK(s.prm.budget == pcaprm::sample_counting::checks);
    CHECK(s.prm.subdivision == pcaprm::motion_subdivision::resolution);
    CHECK(s.prm.edges == pcaprm::edge_evaluation::screened); // docs/paper.md, 1b
    CHECK(s.prm.lazy_screen == 4.0);
    // strict on yellow-can: no line samples or direct attempts, 40 neighbours, M_S hands near
    // the centre's; on t-object the general rows (20 neighbours, line samples).
    CHECK(s.prm.interpolated_samples == 0);
    CHECK(s.prm.roadmap.neighbors == 40);
    CHECK(s.regions.growth_hand_half_range == 0.5);
    CHECK(profile_options(grasp_profile::strict, yc, sampler_kind::pca).pca_window == 30);
    CHECK(profile_options(grasp_profile::strict, t, sampler_kind::pca).pca_window == 100);
    CHECK(profile_options(grasp_profile::paper, yc, sampler_kind::pca).pca_window == 0);
    CHECK(profile_options(grasp_profile::kautham_2013, yc, sampler_kind::pca).pca_window == 0);
    const auto st = profile_options(grasp_profile::strict, t, sampler_kind::pca);
    CHECK(st.prm.interpolated_samples == 3);
    CHECK(st.prm.roadmap.neighbors == 20);
    CHECK(st.regions.growth_hand_half_range == 0.0);
    // kautham-2013: per-task file values (TX90_RHand_PCA_TableSevenCans.xml: delta_R 250,
    // delta_I 30, 10 neighbours; the t-object PCA files: 20 neighbours; Gaussian files: 40, the
    // t-object one with step 0.2), their local planner and counting.
    const auto kyc = profile_options(grasp_profile::kautham_2013, yc, sampler_kind::pca);
    CHECK(kyc.prm.delta_r == 0.250);
    CHECK(kyc.prm.delta_i == 0.030);
    CHECK(kyc.prm.roadmap.neighbors == 10);
    CHECK(kyc.prm.count_free_vs);
    CHECK(kyc.prm.count_free_ms);
    CHECK(kyc.prm.resolution == 0.5);
    CHECK(kyc.prm.verify_factor == 1.0);
    CHECK(kyc.prm.edges == pcaprm::edge_evaluation::eager);
    CHECK(kyc.prm.subdivision == pcaprm::motion_subdivision::power_of_two);
    CHECK(kyc.metric == edge_metric::joint_radians);
    CHECK(kyc.prm.budget == pcaprm::sample_counting::attempts);
    CHECK(kyc.prm.restart == pcaprm::delta_m_restart::goal_region);
    CHECK(kyc.regions.self_collision_redraws == 10);
    CHECK(
        profile_options(grasp_profile::kautham_2013, t, sampler_kind::pca).prm.roadmap.neighbors ==
        20);
    const auto ktg = profile_options(grasp_profile::kautham_2013, t, sampler_kind::gaussian);
    CHECK(ktg.prm.roadmap.neighbors == 40);
    CHECK(ktg.prm.resolution == 0.2);
    CHECK_FALSE(ktg.prm.count_free_vs); // draws for the baselines
    CHECK(ktg.baseline == pcaprm::baseline_region::authors_2013);
    CHECK(ktg.bridge_points == 10);
    CHECK(ktg.gaussian_sigma.head<6>().isConstant(0.005));
    CHECK(ktg.gaussian_sigma.tail<5>().isConstant(0.1));
    CHECK(profile_options(grasp_profile::kautham_2013, yc, sampler_kind::bridge).prm.delta_i ==
          0.050);
}

TEST_CASE("settings override a profile; bad settings name the key and the value") {
    auto o = profile_options(grasp_profile::strict, scene("t-object"), sampler_kind::pca);
    apply_setting("neighbours=33", o);
    apply_setting("baseline=fixed_goal_ball", o);
    apply_setting("metric=joint_radians", o);
    apply_setting("half_width_sigmas=4.5", o);
    apply_setting("connect_query_sources=3", o);
    apply_setting("growth_hand_half_range=0.25", o);
    CHECK(o.prm.connect_query_sources == 3);
    CHECK(o.regions.growth_hand_half_range == 0.25);
    CHECK_THROWS_AS(apply_setting("connect_query_sources=8", o), pcaprm::error);
    CHECK_THROWS_AS(apply_setting("growth_hand_half_range=-1", o), pcaprm::error);
    CHECK(o.prm.roadmap.neighbors == 33);
    CHECK(o.baseline == pcaprm::baseline_region::fixed_goal_ball);
    CHECK(o.metric == edge_metric::joint_radians);
    CHECK(o.half_width_sigmas == 4.5);
    CHECK_THROWS_WITH_AS(apply_setting("neighbors=0", o), doctest::Contains("neighbors"),
                         pcaprm::error);
    CHECK_THROWS_WITH_AS(apply_setting("delta_r=nan", o), doctest::Contains("delta_r"),
                         pcaprm::error);
    CHECK_THROWS_WITH_AS(apply_setting("k_vs=1.5", o), doctest::Contains("integer"), pcaprm::error);
    CHECK_THROWS_WITH_AS(apply_setting("colour=red", o), doctest::Contains("unknown setting"),
                         pcaprm::error);
    CHECK_THROWS_WITH_AS(apply_setting("baseline", o), doctest::Contains("key=value"),
                         pcaprm::error);
    CHECK_THROWS_WITH_AS(apply_setting("restart=sometimes", o), doctest::Contains("restart"),
                         pcaprm::error);
}

TEST_CASE("joint-radian metric: arm joints scale by their range, hand joints through the PMDs") {
    const auto t = task("t-object");
    configuration a = t.goal, b = t.goal;
    b(0) += 0.01; // joint 1: range 360 deg
    CHECK(joint_distance(a, b) == doctest::Approx(0.01 * 2.0 * std::numbers::pi));
    b = a;
    b(7) += 0.1; // the first PMD moves several hand joints
    const double d = joint_distance(a, b);
    CHECK(d > 0.0);
    CHECK(d == doctest::Approx((tx90_sah::hand_joints(a) - tx90_sah::hand_joints(b)).norm()));
    const auto space = pcaprm::box_space<11>::unit_cube();
    const tx90_sah_edge_metric controls{edge_metric::controls}, joints{edge_metric::joint_radians};
    CHECK(controls(space, a, b) == doctest::Approx(0.1));
    CHECK(joints(space, a, b) == doctest::Approx(d));
}

TEST_CASE("self-colliding hand redraws (authors' code): far fewer self-colliding hands drawn") {
    const auto t = task("t-object");
    const tx90_sah model = make_tx90_sah(t);
    auto self = make_tx90_sah_hand_self_checker(model);
    auto share = [&](int redraws) {
        hand_arm_region_options ro;
        ro.self_collision_redraws = redraws;
        const auto regions = make_hand_arm_regions(
            model, t.goal, ro,
            std::make_shared<tx90_sah_checker>(make_tx90_sah_hand_self_checker(model)));
        std::mt19937_64 rng(4);
        int lifted = 0, colliding = 0;
        for (int i = 0; i < 400; ++i) {
            const auto q = regions.growth_region(t.goal, 0.05).sample(rng);
            if (!q) continue;
            ++lifted;
            colliding += self.is_valid(*q) ? 0 : 1;
        }
        REQUIRE(lifted > 200);
        return static_cast<double>(colliding) / lifted;
    };
    const double without = share(0), with = share(10);
    MESSAGE("self-colliding hands: " << without << " without redraws, " << with << " with 10");
    CHECK(without > 0.3);
    CHECK(with < 0.05);
    // Redraws need the predicate that judges them.
    hand_arm_region_options ro;
    ro.self_collision_redraws = 10;
    CHECK_THROWS_WITH_AS((void)make_hand_arm_regions(model, t.goal, ro),
                         doctest::Contains("needs a hand self-collision predicate"), pcaprm::error);
}

TEST_CASE("strict profile: every solved t-object path is collision-free under the strict "
          "re-check; kautham-2013 reports its paths as solved, verified or not") {
    const auto t = task("t-object");
    int strict_solved = 0, kautham_solved = 0;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        CAPTURE(seed);
        const auto o = profile_options(grasp_profile::strict, scene("t-object"), sampler_kind::pca);
        const auto r = plan_grasp(t, sampler_kind::pca, seed, o);
        if (r.solved()) {
            ++strict_solved;
            CHECK(
                verify_path(t, self_collision::full, r.path, strict_verification_resolution).valid);
            CHECK(r.attempts == r.samples); // one check per PCA, M_S or line draw
        }
        const auto k =
            profile_options(grasp_profile::kautham_2013, scene("t-object"), sampler_kind::pca);
        const auto rk = plan_grasp(t, sampler_kind::pca, seed, k);
        if (rk.solved()) {
            ++kautham_solved;
            CHECK(rk.path.front() == t.init);
            CHECK(rk.path.back() == t.goal);
            // The coarse local planner needs far fewer checks per edge than the strict one.
            CHECK(rk.motion_config_checks < 20 * rk.motion_checks);
        }
    }
    CHECK(strict_solved >= 5);
    CHECK(kautham_solved >= 5);
}

// ---------------------------------------------------------------------------------------------
// The settings registry

namespace {
// A second robot's options: the members every robot's planner options share, nothing of the
// TX90 + SAH (apps::plan_options has these).
struct other_robot_options {
    pcaprm::region_prm_parameters prm;
    double half_width_sigmas = 3.0, min_half_width = 1e-3;
    std::size_t pca_window = 0;
    pcaprm::baseline_region baseline = pcaprm::baseline_region::component_ball;
    int bridge_points = 1;
};
} // namespace

TEST_CASE("registry: every key once; the text of every value reads back as the same value") {
    std::set<std::string> keys;
    for_each_registered_setting([&](const auto& e) {
        CAPTURE(e.info.key);
        CHECK(keys.insert(std::string(e.info.key)).second);
        if (!e.info.alias.empty()) CHECK(keys.insert(std::string(e.info.alias)).second);
        CHECK_FALSE(e.info.doc.empty());
        CHECK((e.info.type == setting_type::named) == !e.info.names.empty());
    });
    // The hand-arm options' entries (all but other robots'); each round-trips, every profile.
    std::size_t n = 0;
    for_each_setting<grasp_options>([&](const auto&) { ++n; });
    CHECK(n >= 30);
    CHECK(n <= keys.size() - 1); // one alias
    for (const auto p : {grasp_profile::strict, grasp_profile::paper, grasp_profile::kautham_2013})
        for (const auto k : {sampler_kind::pca, sampler_kind::gaussian}) {
            const auto o = profile_options(p, scene("yellow-can"), k);
            grasp_options copy; // defaults, then every value of o through its text
            for (const auto& [key, text] : setting_values(o))
                apply_setting(key + "=" + text, copy);
            CHECK(setting_values(copy) == setting_values(o));
            CHECK(copy.prm.delta_r == o.prm.delta_r);
            CHECK(copy.gaussian_sigma == o.gaussian_sigma);
            CHECK(copy.bridge_sigma == o.bridge_sigma);
        }
}

TEST_CASE("registry: one rule for integers (10 and 1e1 alike, 1.5 refused), numbers and names") {
    grasp_options o;
    apply_setting("k_vs=1e1", o);
    CHECK(o.prm.k_vs == 10);
    apply_setting("max_samples=2.5e4", o);
    CHECK(o.prm.max_samples == 25000);
    apply_setting("delta_r=5e-2", o);
    CHECK(o.prm.delta_r == 0.05);
    for (const char* bad : {"k_vs=1.5", "k_vs=1e-1", "k_vs=-1", "k_vs=1000001", "k_vs=ten",
                            "k_vs=", "k_vs=0x10", "k_vs= 10", "k_vs=inf"})
        CHECK(thrown([&] { apply_setting(bad, o); }) ==
              "pcaprm: invalid parameter: setting k_vs: '" +
                  std::string(std::string_view(bad).substr(5)) +
                  "' is not an integer in [0, 1000000]");
    CHECK_THROWS_WITH_AS(apply_setting("delta_r=0x1p-3", o), doctest::Contains("is not a number"),
                         pcaprm::error);
    CHECK_THROWS_WITH_AS(apply_setting("delta_r=0", o),
                         doctest::Contains("setting delta_r: '0' is not a finite number > 0"),
                         pcaprm::error);
    CHECK_THROWS_WITH_AS(apply_setting("verify_factor=0.5", o),
                         doctest::Contains("'0.5' is not a finite number >= 1"), pcaprm::error);
    CHECK_THROWS_WITH_AS(apply_setting("lazy_screen=0.5", o),
                         doctest::Contains("'0.5' is not a finite number >= 1"), pcaprm::error);
    CHECK_THROWS_WITH_AS(apply_setting("edges=sometimes", o),
                         doctest::Contains("'sometimes' is not eager, screened or lazy"),
                         pcaprm::error);
    apply_setting("edges=lazy", o);
    CHECK(o.prm.edges == pcaprm::edge_evaluation::lazy);
    CHECK_THROWS_WITH_AS(apply_setting("pca_window=1", o),
                         doctest::Contains("'1' is not 0 (no forgetting) or an integer in [2, "),
                         pcaprm::error);
    CHECK_THROWS_WITH_AS(apply_setting("count_free_vs=yes", o),
                         doctest::Contains("'yes' is not true or false"), pcaprm::error);
    // Named values are the enums' values.
    apply_setting("restart=goal_region", o);
    CHECK(o.prm.restart == pcaprm::delta_m_restart::goal_region);
    apply_setting("subdivision=power_of_two", o);
    CHECK(o.prm.subdivision == pcaprm::motion_subdivision::power_of_two);
    apply_setting("budget=attempts", o);
    CHECK(o.prm.budget == pcaprm::sample_counting::attempts);
    apply_setting("baseline=authors_2013", o);
    CHECK(o.baseline == pcaprm::baseline_region::authors_2013);
    apply_setting("metric=joint_radians", o);
    CHECK(o.metric == edge_metric::joint_radians);
    apply_setting("gaussian_sigma_arm=0.02", o);
    CHECK(o.gaussian_sigma.head<6>().isConstant(0.02));
    CHECK(o.gaussian_sigma.tail<5>().isConstant(default_baseline_sigma()(10)));
    apply_setting("neighbors=7", o); // the alias
    CHECK(o.prm.roadmap.neighbors == 7);
}

TEST_CASE("registry: an entry applies to the options types that have its member") {
    other_robot_options r;
    apply_setting("neighbours=12", r);
    apply_setting("pca_window=30", r);
    apply_setting("bridge_points=4", r);
    CHECK(r.prm.roadmap.neighbors == 12);
    CHECK(r.pca_window == 30);
    CHECK(r.bridge_points == 4);
    std::set<std::string> common, hand_arm, prm_only;
    for_each_setting<other_robot_options>(
        [&](const auto& e) { common.insert(std::string(e.info.key)); });
    for_each_setting<grasp_options>([&](const auto& e) {
        if (!common.count(std::string(e.info.key))) hand_arm.insert(std::string(e.info.key));
    });
    for_each_setting<region_prm_options>(
        [&](const auto& e) { prm_only.insert(std::string(e.info.key)); });
    CHECK(hand_arm == std::set<std::string>{"gaussian_sigma_arm", "gaussian_sigma_hand",
                                            "bridge_sigma_arm", "bridge_sigma_hand",
                                            "self_collision_redraws", "growth_hand_half_range",
                                            "narrow_phase", "verification", "metric"});
    CHECK(prm_only.size() == 21);
    CHECK(prm_only.count("motion_check"));
    CHECK_FALSE(prm_only.count("half_width_sigmas"));
    CHECK(prm_only.count("neighbours"));
    CHECK_THROWS_WITH_AS(apply_setting("metric=controls", r),
                         "pcaprm: invalid parameter: setting 'metric' does not apply to these "
                         "options",
                         pcaprm::error);
    CHECK_THROWS_WITH_AS(apply_setting("colour=red", r),
                         "pcaprm: invalid parameter: unknown setting 'colour'", pcaprm::error);
}

TEST_CASE("bad settings: the same words through --set, a scene file and a shortcut flag") {
    struct bad_case {
        const char* key;
        const char* flag; // nullptr: the key has no shortcut
        nlohmann::json value;
        const char* text;
        const char* words;
    };
    const bad_case cases[] = {
        {"k_vs", "--k-vs", 1000001, "1000001",
         "setting k_vs: '1000001' is not an integer in [0, 1000000]"}, // out of range
        {"delta_r", "--delta-r", -0.5, "-0.5",
         "setting delta_r: '-0.5' is not a finite number > 0"}, // out of range
        {"delta_i", "--delta-i", "abc", "abc", "setting delta_i: 'abc' is not a number"}, // type
        {"k_ms", "--k-ms", 1.5, "1.5",
         "setting k_ms: '1.5' is not an integer in [0, 1000000]"}, // not an integer
        {"baseline", "--baseline", "sideways", "sideways",
         "setting baseline: 'sideways' is not component_ball, authors_2013 or fixed_goal_ball"},
        {"count_free_vs", nullptr, "maybe", "maybe",
         "setting count_free_vs: 'maybe' is not true or false"}, // type
        {"colour", nullptr, "red", "red", "unknown setting 'colour'"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.key);
        grasp_options o;
        const std::string row = std::string(c.key) + "=" + c.text;
        CHECK(thrown([&] { apply_setting(row, o); }) ==
              std::string("pcaprm: invalid parameter: ") + c.words);
        CHECK(parse_flags({"--set", row}) == ""); // --set collects; the planner refuses
        if (c.flag) CHECK(parse_flags({c.flag, c.text}) == std::string(c.flag) + ": " + c.words);
        for (const char* where : {"/planner/settings", "/planner/profiles/strict/settings",
                                  "/planner/profiles/kautham-2013/pca"}) {
            nlohmann::json j = nlohmann::json::parse(R"({
              "format": "pcaprm-scene/1", "name": "mine",
              "robot": {"model": "tx90-sah", "base": {"position": [0, 0, 0], "yaw": 0}},
              "obstacles": [],
              "query": {"init": {"controls": [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5]},
                        "goal": {"controls": [0.4, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5]}}
            })");
            j[nlohmann::json::json_pointer(std::string(where) + "/" + c.key)] = c.value;
            CHECK(thrown([&] { (void)parse_scene(j, "x.json"); }) ==
                  std::string("pcaprm: invalid parameter: x.json: ") + where + "/" + c.key + ": " +
                      c.words);
        }
    }
    // The shortcuts are the registry's flagged entries, and land as key=value in order.
    std::vector<std::string> settings;
    CHECK(parse_flags({"--set", "k_vs=3", "--k-vs", "1e1", "--neighbors", "33", "--baseline",
                       "authors_2013"},
                      &settings) == "");
    CHECK(settings ==
          std::vector<std::string>{"k_vs=3", "k_vs=1e1", "neighbours=33", "baseline=authors_2013"});
    grasp_options o;
    for (const auto& s : settings)
        apply_setting(s, o);
    CHECK(o.prm.k_vs == 10);
    CHECK(o.prm.roadmap.neighbors == 33);
}

TEST_CASE("precedence: profile rows, the file's rows for the profile and sampler family, the "
          "file's settings, the command line") {
    auto s = scene("yellow-can");
    const auto strict = profile_options(grasp_profile::strict, s, sampler_kind::pca);
    CHECK(strict.prm.roadmap.neighbors == 40); // the file's strict row over the profile's 20
    CHECK(strict.pca_window == 30);
    CHECK(profile_options(grasp_profile::strict, s.task, sampler_kind::pca, {})
              .prm.roadmap.neighbors == 20); // without the file's rows: the profile's
    s.settings = {"neighbours=50"};
    CHECK(options_with_settings(grasp_profile::strict, s, sampler_kind::pca, {})
              .prm.roadmap.neighbors == 50);
    CHECK(options_with_settings(grasp_profile::strict, s, sampler_kind::pca, {"neighbours=60"})
              .prm.roadmap.neighbors == 60);
    // kautham-2013: the family rows of the file (pca: the PCA file's 10, baseline: the Gaussian
    // file's 40).
    CHECK(profile_options(grasp_profile::kautham_2013, s, sampler_kind::growth_region)
              .prm.roadmap.neighbors == 10);
    CHECK(profile_options(grasp_profile::kautham_2013, s, sampler_kind::bridge)
              .prm.roadmap.neighbors == 40);
    // A profile the file does not tune: the profile's rows only.
    CHECK(profile_options(grasp_profile::paper, s, sampler_kind::pca).prm.roadmap.neighbors == 10);
}

TEST_CASE("a renamed copy of every shipped task gets the same options, every profile and "
          "sampler") {
    std::size_t keys = 0;
    for_each_setting<grasp_options>([&](const auto&) { ++keys; });
    CHECK(keys >= 30);
    const auto dir = std::filesystem::temp_directory_path() / "pcaprm-renamed-tasks";
    std::filesystem::create_directories(dir);
    for (const auto& name : shipped_task_names()) {
        CAPTURE(name);
        std::ifstream in(task_file(name));
        std::string text((std::istreambuf_iterator<char>(in)), {});
        const std::string from = "\"name\": \"" + name + "\"";
        const auto at = text.find(from);
        REQUIRE(at != std::string::npos);
        text.replace(at, from.size(), "\"name\": \"my-copy-of-" + name + "\"");
        const auto copy_file = (dir / ("copy-of-" + name + ".json")).string();
        std::ofstream(copy_file) << text;
        const auto original = load_task_scene(name), copy = load_scene(copy_file);
        CHECK(copy.task.name == "my-copy-of-" + name);
        for (const auto p :
             {grasp_profile::strict, grasp_profile::paper, grasp_profile::kautham_2013})
            for (const auto k : {sampler_kind::pca, sampler_kind::gaussian, sampler_kind::bridge,
                                 sampler_kind::growth_region}) {
                const std::string profile = to_string(p), sampler = to_string(k);
                CAPTURE(profile);
                CAPTURE(sampler);
                const auto a = setting_values(profile_options(p, original, k));
                CHECK(a.size() == keys); // every key compared
                CHECK(a == setting_values(profile_options(p, copy, k)));
            }
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("the shipped tasks carry their tunings: the yellow-can strict rows, the authors' "
          "per-task values") {
    const auto yc = scene("yellow-can");
    REQUIRE(yc.profiles.count("strict"));
    CHECK(yc.profiles.at("strict").settings.size() == 5);
    const auto t = scene("t-object");
    CHECK_FALSE(t.profiles.count("strict"));
    const auto kb = profile_options(grasp_profile::kautham_2013, t, sampler_kind::bridge);
    CHECK(kb.prm.resolution == 0.2);
    CHECK(kb.prm.roadmap.neighbors == 40);
    CHECK(profile_options(grasp_profile::kautham_2013, scene("table-six-cans"), sampler_kind::pca)
              .prm.roadmap.neighbors == 10); // no rows: the task's paper value
}

TEST_CASE("docs/settings.md is made from the registry") {
    const auto expected = settings_markdown();
    const std::filesystem::path file =
        std::filesystem::path(PCAPRM_SOURCE_DIR) / "docs/settings.md";
    if (const char* w = std::getenv("PCAPRM_WRITE_DOCS"); w && std::string(w) == "1")
        std::ofstream(file) << expected;
    std::ifstream in(file);
    const std::string actual((std::istreambuf_iterator<char>(in)), {});
    CHECK_MESSAGE(actual == expected, "docs/settings.md is out of date with the registry: run "
                                      "PCAPRM_WRITE_DOCS=1 test_profiles -tc='docs*'");
    // Every key is in it (other robots' too), and --list-settings names every hand-arm key.
    for_each_registered_setting([&](const auto& e) {
        CHECK(actual.find("| `" + std::string(e.info.key) + "`") != std::string::npos);
    });
    const auto listing = settings_listing<grasp_options>();
    for_each_setting<grasp_options>([&](const auto& e) {
        CHECK(listing.find(std::string(e.info.key) + "=") != std::string::npos);
    });
}

namespace {
// The JSON Schema of one setting's value, from its registry entry (data/scene.schema.json,
// $defs/settings). Stricter than the reader where JSON has the type: numbers are JSON numbers,
// booleans JSON booleans (the reader also takes their text, as --set does).
nlohmann::ordered_json schema_number(double x) {
    if (x == std::floor(x) && std::fabs(x) < 1e15) return static_cast<long long>(x);
    return x;
}

nlohmann::ordered_json setting_schema(const setting_info& s) {
    nlohmann::ordered_json j;
    switch (s.type) {
    case setting_type::boolean:
        j["type"] = "boolean";
        break;
    case setting_type::named:
        j["enum"] = nlohmann::ordered_json::array();
        for (const auto n : s.names)
            j["enum"].push_back(std::string(n));
        break;
    case setting_type::integer:
    case setting_type::number:
        j["type"] = s.type == setting_type::integer ? "integer" : "number";
        if (std::isfinite(s.range.lo))
            j[s.range.lo_open ? "exclusiveMinimum" : "minimum"] = schema_number(s.range.lo);
        if (std::isfinite(s.range.hi))
            j[s.range.hi_open ? "exclusiveMaximum" : "maximum"] = schema_number(s.range.hi);
        if (std::isfinite(s.refused)) j["not"] = {{"const", schema_number(s.refused)}};
        break;
    }
    return j;
}

nlohmann::ordered_json settings_schema_properties() {
    nlohmann::ordered_json p = nlohmann::ordered_json::object();
    for_each_registered_setting([&](const auto& e) { // a scene file may be any robot's
        p[std::string(e.info.key)] = setting_schema(e.info);
        if (!e.info.alias.empty()) p[std::string(e.info.alias)] = setting_schema(e.info);
    });
    return p;
}
} // namespace

TEST_CASE("data/scene.schema.json knows the settings the registry knows") {
    const auto expected = settings_schema_properties();
    std::ifstream in(std::filesystem::path(PCAPRM_SOURCE_DIR) / "data/scene.schema.json");
    const auto schema = nlohmann::json::parse(in);
    const auto& settings = schema.at("$defs").at("settings");
    CHECK(settings.at("additionalProperties") == false);
    const bool same = nlohmann::json(expected) == settings.at("properties");
    if (!same) { // what to paste into $defs/settings/properties, one line per key
        std::string lines;
        for (const auto& [k, v] : expected.items())
            lines += "        \"" + k + "\": " + v.dump() + ",\n";
        MESSAGE("expected $defs/settings/properties:\n" << lines);
    }
    if (!same && std::getenv("PCAPRM_WRITE_DOCS")) { // generated like docs/settings.md
        const auto file = std::filesystem::path(PCAPRM_SOURCE_DIR) / "data/scene.schema.json";
        std::string text;
        {
            std::ifstream f(file);
            text.assign(std::istreambuf_iterator<char>(f), {});
        }
        const auto start = text.find("\"properties\": {\n", text.find("\"Planner settings, key"));
        const auto body = start + std::string("\"properties\": {\n").size();
        const auto end = text.find("\n      }", body);
        REQUIRE(start != std::string::npos);
        REQUIRE(end != std::string::npos);
        std::string lines;
        for (const auto& [k, v] : expected.items())
            lines +=
                (lines.empty() ? "" : ",\n") + std::string("        \"") + k + "\": " + v.dump();
        text = text.substr(0, body) + lines + text.substr(end);
        std::ofstream(file) << text;
        MESSAGE("rewrote " << file.string());
        return;
    }
    CHECK_MESSAGE(same, "data/scene.schema.json's $defs/settings is out of date with the registry "
                        "(PCAPRM_WRITE_DOCS=1 test_profiles -tc='data/scene.schema.json*' "
                        "rewrites it)");
}

// validate_options checks every setting against the range its entry declares (the range is
// written once, for parsing and checking alike): a value just outside it, set directly, is
// refused naming the key; the value at the bound of a closed range is taken.
TEST_CASE("validate_options refuses any value outside its registered range, by key") {
    std::size_t checked = 0;
    for_each_setting<grasp_options>([&](const auto& e) {
        const setting_info& info = e.info;
        std::vector<double> outside;
        if (info.type == setting_type::boolean) return;
        if (info.type == setting_type::named) {
            outside.push_back(static_cast<double>(info.names.size()));
        } else {
            if (std::isfinite(info.range.lo))
                outside.push_back(info.range.lo_open ? info.range.lo : info.range.lo - 1.0);
            if (std::isfinite(info.range.hi))
                outside.push_back(info.range.hi_open ? info.range.hi : info.range.hi + 1.0);
        }
        for (const double v : outside) {
            if (v < 0.0 && info.type == setting_type::integer) continue; // unsigned members
            auto o = grasp_options_for(load_task("t-object"));
            validate_options(o); // the task's options are valid
            write_setting(e, o, v);
            CAPTURE(info.key);
            CAPTURE(v);
            const std::string want = "setting " + std::string(info.key) + ":";
            CHECK_THROWS_WITH_AS(validate_options(o), doctest::Contains(want.c_str()),
                                 pcaprm::error);
            ++checked;
        }
    });
    CHECK(checked >= 20);
}
