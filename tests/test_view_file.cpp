// The viewer's file (pcaprm/apps/view_file.hpp, docs/viewer.md): frames every `step` through
// every waypoint, the world poses the checker uses, a trace that leaves the run unchanged, and
// the V_S-on-wrist box that bounds the linearised image of V_S.
#include <doctest/doctest.h>

#include <pcaprm/apps/task_files.hpp>
#include <pcaprm/apps/view_file.hpp>

#include <array>
#include <random>
#include <set>

using namespace pcaprm;
using apps::configuration;

namespace {
Eigen::Isometry3d pose_of(const nlohmann::json& p) {
    REQUIRE(p.size() == 7);
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    t.linear() = Eigen::Quaterniond(p[6].get<double>(), p[3].get<double>(), p[4].get<double>(),
                                    p[5].get<double>())
                     .toRotationMatrix();
    return t;
}

// The world pose of every robot shape at c, as the FCL checker places them.
std::vector<Eigen::Isometry3d> world_poses(const tasks::task& t, const configuration& c) {
    const auto model = apps::make_tx90_sah(t);
    robots::tx90_sah::frames_type frames;
    model.link_frames(c, frames);
    std::vector<Eigen::Isometry3d> out;
    for (const auto& s : robots::tx90_sah_shapes())
        out.push_back(frames[s.link] * s.shape.pose);
    return out;
}

void check_poses(const nlohmann::json& poses, const std::vector<Eigen::Isometry3d>& expected) {
    REQUIRE(poses.size() == expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        const auto got = pose_of(poses[i]);
        CHECK((got.translation() - expected[i].translation()).norm() < 2e-6);
        CHECK((got.linear() - expected[i].linear()).cwiseAbs().maxCoeff() < 1e-6);
    }
}
} // namespace

TEST_CASE("interpolate: frames at most `step` apart, every waypoint kept, arc length") {
    const std::vector<configuration> path{configuration::Constant(0.2),
                                          configuration::Constant(0.5),
                                          configuration::Constant(0.5), // a zero-length segment
                                          configuration::Constant(0.3)};
    const double step = 0.01;
    const auto ip = apps::interpolate(path, step);
    REQUIRE(ip.frames.size() == ip.s.size());
    REQUIRE(ip.frames.size() == ip.segment.size());
    // ceil(0.3 sqrt(11) / 0.01) + 1 (zero-length) + ceil(0.2 sqrt(11) / 0.01) + the end
    CHECK(ip.frames.size() == 100 + 1 + 67 + 1);
    for (std::size_t k = 0; k + 1 < ip.frames.size(); ++k) {
        CHECK((ip.frames[k + 1] - ip.frames[k]).norm() <= step + 1e-12);
        CHECK(ip.s[k + 1] >= ip.s[k]);
    }
    for (const auto& w : path) {
        bool found = false;
        for (const auto& f : ip.frames)
            found = found || f == w;
        CHECK(found);
    }
    CHECK(ip.frames.front() == path.front());
    CHECK(ip.frames.back() == path.back());
    CHECK(ip.s.back() == doctest::Approx(apps::path_length(path)).epsilon(1e-12));
    CHECK(ip.segment.back() == 3);
    CHECK(apps::interpolate(std::vector{path[0]}, step).frames.size() == 1);
    CHECK_THROWS_WITH_AS((void)apps::interpolate(path, 0.0),
                         doctest::Contains("viewer step must be a finite number > 0"), error);
    CHECK_THROWS_AS((void)apps::interpolate(path, std::nan("")), error);
}

TEST_CASE("view_json: every shape, the checker's world poses along the path, init and goal") {
    const auto t = apps::load_task("t-object");
    const std::vector<configuration> path{t.init, t.goal};
    const apps::view_run run{"t-object", "pca", "strict", "full", "solved", 7, true, true};
    const auto j = apps::view_json(t, run, path, nullptr, 0.05);
    CHECK(j["format"] == "pcaprm-view/2");
    CHECK(j["meshes"] == nlohmann::json::array()); // the TX90 + SAH and t-object: no meshes
    CHECK(j["run"]["seed"] == 7);
    const auto shapes = robots::tx90_sah_shapes();
    REQUIRE(j["robot"]["shapes"].size() == shapes.size());
    for (std::size_t i = 0; i < shapes.size(); ++i) {
        CHECK(j["robot"]["shapes"][i]["name"] == std::string(shapes[i].shape.name));
        CHECK(j["robot"]["shapes"][i]["link"] == shapes[i].link);
    }
    CHECK(j["robot"]["shapes"][0]["group"] == "arm");
    CHECK(j["robot"]["shapes"].back()["group"] == "ring");
    // The task's obstacles and the fixed TX90 base, with their world poses.
    const auto scene = apps::task_scene(t);
    REQUIRE(j["scene"]["shapes"].size() == t.obstacles.size() + 1);
    for (std::size_t i = 0; i < scene.size(); ++i) {
        CHECK(j["scene"]["shapes"][i]["name"] == std::string(scene[i].name));
        CHECK((pose_of(j["scene"]["shapes"][i]["pose"]).translation() - scene[i].pose.translation())
                  .norm() < 2e-6);
    }
    const auto& p = j["path"];
    const std::size_t frames = p["frames"].get<std::size_t>();
    CHECK(frames == static_cast<std::size_t>(std::ceil((t.goal - t.init).norm() / 0.05)) + 1);
    REQUIRE(p["poses"].size() == frames);
    REQUIRE(p["controls"].size() == frames);
    REQUIRE(p["wrist"].size() == frames);
    check_poses(p["poses"][0], world_poses(t, t.init));
    check_poses(p["poses"][frames - 1], world_poses(t, t.goal));
    const std::size_t mid = frames / 2;
    configuration c;
    for (Eigen::Index i = 0; i < c.size(); ++i)
        c(i) = p["controls"][mid][static_cast<std::size_t>(i)].get<double>();
    check_poses(p["poses"][mid], world_poses(t, c));
    check_poses(j["goal"]["poses"], world_poses(t, t.goal));
    const auto wrist = apps::make_tx90_sah(t).flange_position(t.goal);
    CHECK(std::abs(j["goal"]["wrist"][2].get<double>() - wrist.z()) < 1e-6);
    CHECK(j["roadmap"].is_null());
    CHECK(j["pca_box"].is_null());
    // Not solved: the start alone.
    const auto unsolved = apps::view_json(t, run, {}, nullptr);
    CHECK(unsolved["path"]["frames"] == 1);
    check_poses(unsolved["path"]["poses"][0], world_poses(t, t.init));
}

TEST_CASE("plan_grasp with a trace: the same run, the roadmap and the final V_S recorded") {
    const auto t = apps::load_task("yellow-can");
    auto o = apps::grasp_options_for(t);
    o.prm.max_samples = 20000;
    const auto plain = apps::plan_grasp(t, apps::sampler_kind::pca, std::uint64_t{1}, o);
    auto checker = apps::make_tx90_sah_checker(t, o.level);
    std::mt19937_64 rng(1);
    apps::grasp_trace trace;
    const auto traced = apps::plan_grasp(checker, t, apps::sampler_kind::pca, rng, o, &trace);
    REQUIRE(plain.solved());
    CHECK(traced.samples == plain.samples);
    CHECK(traced.path == plain.path);
    REQUIRE(trace.nodes.size() == traced.nodes);
    CHECK(trace.edges.size() == traced.edges);
    CHECK(trace.nodes[0] == t.init);
    CHECK(trace.nodes[1] == t.goal);
    // Solved: the start is in the goal's component.
    CHECK(std::binary_search(trace.goal_component.begin(), trace.goal_component.end(), 0u));
    CHECK(std::binary_search(trace.goal_component.begin(), trace.goal_component.end(), 1u));
    CHECK(trace.pca_set_size == traced.pca_set_size);
    REQUIRE(trace.final_pca_box.has_value()); // |S| >= 11 on this run
    CHECK(trace.final_pca_box->centre().allFinite());
    const apps::view_run run{"yellow-can", "pca", "strict", "full", "solved", 1, true, true};
    const auto j = apps::view_json(t, run, traced.path, &trace);
    CHECK(j["roadmap"]["wrist"].size() == traced.nodes);
    CHECK(j["roadmap"]["edges"].size() == traced.edges);
    CHECK(j["pca_box"]["set_size"] == traced.pca_set_size);
    // A baseline has no V_S.
    apps::grasp_trace gauss;
    std::mt19937_64 rng2(1);
    o.prm.max_samples = 2000;
    (void)apps::plan_grasp(checker, t, apps::sampler_kind::gaussian, rng2, o, &gauss);
    CHECK_FALSE(gauss.final_pca_box.has_value());
    CHECK(gauss.nodes.size() >= 2);
}

TEST_CASE("project_on_wrist: the box bounds the image of V_S, tight at the supporting corners") {
    const auto t = apps::load_task("yellow-can");
    const auto model = apps::make_tx90_sah(t);
    // A small, tilted V_S around the goal: small enough for the linearisation to hold.
    using matrix = Eigen::Matrix<double, apps::dimension, apps::dimension>;
    std::mt19937_64 rng(5);
    std::normal_distribution<double> n01;
    matrix m;
    for (Eigen::Index i = 0; i < m.size(); ++i)
        m(i) = n01(rng);
    const matrix axes = Eigen::HouseholderQR<matrix>(m).householderQ();
    configuration h;
    for (Eigen::Index i = 0; i < h.size(); ++i)
        h(i) = 0.002 + 0.001 * double(i);
    const pca_box<apps::dimension> box(t.goal, axes, h);
    const auto w = apps::project_on_wrist(model, box);
    CHECK((w.centre - model.flange_position(t.goal)).norm() < 1e-12);
    CHECK((w.axes.transpose() * w.axes - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9);
    CHECK(w.axes.determinant() > 0.0);
    CHECK(w.half_widths(0) >= w.half_widths(1));
    CHECK(w.half_widths(1) >= w.half_widths(2));
    CHECK(w.half_widths(2) > 0.0);
    // Random points of V_S map inside the box (1% slack for the curvature).
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 2000; ++k) {
        configuration x;
        for (Eigen::Index i = 0; i < x.size(); ++i)
            x(i) = u(rng) * h(i);
        const Eigen::Vector3d local =
            w.axes.transpose() * (model.flange_position(t.goal + axes * x) - w.centre);
        for (int a = 0; a < 3; ++a)
            CHECK(std::abs(local(a)) <= 1.01 * w.half_widths(a));
    }
    // The corner that supports each axis reaches its half-width (within 1%).
    for (int a = 0; a < 3; ++a) {
        configuration corner;
        for (Eigen::Index i = 0; i < corner.size(); ++i) {
            configuration e = configuration::Zero();
            e(i) = 1e-6;
            const double slope =
                w.axes.col(a).dot(model.flange_position(t.goal + axes * e) - w.centre);
            corner(i) = slope >= 0.0 ? h(i) : -h(i);
        }
        const double reach =
            w.axes.col(a).dot(model.flange_position(t.goal + axes * corner) - w.centre);
        CHECK(reach == doctest::Approx(w.half_widths(a)).epsilon(0.01));
    }
}

// Issue 19, item 5: a viewer step that would need more than max_view_frames frames is refused
// before a frame is made (1e-9 used to allocate until std::bad_alloc), with the number it needs.
TEST_CASE("interpolate: at most max_view_frames frames, refused with the number needed") {
    CHECK(apps::max_view_frames == 100'000);
    const std::vector<configuration> path{configuration::Constant(0.2),
                                          configuration::Constant(0.5)};
    const double length = (path[1] - path[0]).norm(); // 0.3 sqrt(11) = 0.995
    // One frame under the cap, the cap, one frame over it.
    const double at_cap = length / 99'998.5; // 99,999 parts and the end
    CHECK(apps::view_frame_count(path, at_cap) == 100'000);
    CHECK(apps::interpolate(path, at_cap).frames.size() == 100'000);
    const double over = length / 99'999.5;
    CHECK(apps::view_frame_count(path, over) == 100'001);
    CHECK_THROWS_WITH_AS((void)apps::interpolate(path, over),
                         doctest::Contains("viewer step 9.9"
                                           "4992e-06: the path would need 100001 frames, at most "
                                           "100000 (give a larger step)"),
                         error);
    // The programs' check before planning (the straight line from init to goal) and after.
    CHECK_THROWS_WITH_AS(
        apps::check_view_frames(path, 1e-10, "--viewer-step",
                                "even the straight line from init to goal"),
        "pcaprm: invalid parameter: --viewer-step 1e-10: even the straight line from init to "
        "goal would need 9.95e+09 frames, at most 100000 (give a larger step)",
        error);
    CHECK_THROWS_WITH_AS(apps::check_view_frames(path, 1e-300, "--viewer-step"),
                         doctest::Contains("would need 9.95e+299 frames, at most 100000"), error);
    CHECK_NOTHROW(apps::check_view_frames(path, 0.01, "--viewer-step"));
    CHECK(apps::view_frame_count(std::vector<configuration>{}, 1e-300) == 0);
}

// Issue 28, item 8: every distinct mesh once in the file's `meshes`, its vertices welded (an STL
// file, or an unwelded OBJ like the Panda's, repeats a corner in every triangle that has it),
// shapes naming their entry by index.
namespace {
std::array<long long, 3> micrometres(const Eigen::Vector3d& p) {
    return {std::llround(p.x() * 1e6), std::llround(p.y() * 1e6), std::llround(p.z() * 1e6)};
}

Eigen::Vector3d file_vertex(const nlohmann::json& mesh, std::size_t k) {
    const auto& v = mesh["vertices"];
    return {v[3 * k].get<double>(), v[3 * k + 1].get<double>(), v[3 * k + 2].get<double>()};
}

// The pcaprm-view/1 encoding of a mesh shape (every shape's triangles inline, [[x, y, z], ...]),
// to compare sizes with.
nlohmann::json inline_mesh(const geometry::triangle_mesh& m) {
    nlohmann::json v = nlohmann::json::array(), t = nlohmann::json::array();
    for (const auto& x : m.vertices)
        v.push_back({std::round(x.x() * 1e6) / 1e6, std::round(x.y() * 1e6) / 1e6,
                     std::round(x.z() * 1e6) / 1e6});
    for (const auto& x : m.triangles)
        t.push_back({x[0], x[1], x[2]});
    return {{"vertices", std::move(v)}, {"triangles", std::move(t)}};
}

tasks::obstacle mesh_obstacle(std::shared_ptr<const geometry::triangle_mesh> m, double x,
                              const char* name) {
    tasks::obstacle o;
    o.kind = tasks::obstacle_kind::mesh;
    o.mesh = std::move(m);
    o.centre = Eigen::Vector3d(x, -1.5, 0.3);
    o.name = name;
    return o;
}
} // namespace

TEST_CASE("view_json: each mesh once, vertices welded, the same triangles, a smaller file") {
    // The Panda's link4 collision mesh: 900 vertices for 300 triangles, nothing shared.
    const auto link4 = std::make_shared<const geometry::triangle_mesh>(
        geometry::load_mesh(PCAPRM_SOURCE_DIR "/data/robots/panda/meshes/collision/link4.obj"));
    REQUIRE(link4->vertices.size() == 3 * link4->triangles.size());
    const auto link4_copy = std::make_shared<const geometry::triangle_mesh>(*link4);
    // A tetrahedron as soup (4 corners, 12 vertices), one triangle smaller than the rounding (two
    // corners 1e-8 m apart: degenerate once welded) and one vertex no triangle uses.
    geometry::triangle_mesh tetra;
    const std::array<Eigen::Vector3d, 4> corner{
        Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0, 0.1, 0),
        Eigen::Vector3d(0, 0, 0.1)};
    for (const auto& f :
         std::vector<std::array<int, 3>>{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}) {
        const auto k = static_cast<std::uint32_t>(tetra.vertices.size());
        for (const int c : f)
            tetra.vertices.push_back(corner[static_cast<std::size_t>(c)]);
        tetra.triangles.push_back({k, k + 1, k + 2});
    }
    const auto k = static_cast<std::uint32_t>(tetra.vertices.size());
    tetra.vertices.push_back(corner[1]);
    tetra.vertices.push_back(corner[1] + Eigen::Vector3d(1e-8, 0, 0));
    tetra.vertices.push_back(corner[2]);
    tetra.triangles.push_back({k, k + 1, k + 2});
    tetra.vertices.push_back(Eigen::Vector3d(5, 5, 5)); // unused
    const auto tetra_ptr = std::make_shared<const geometry::triangle_mesh>(tetra);

    auto t = apps::load_task("t-object");
    const std::size_t first = t.obstacles.size(); // then ours, then the TX90's fixed base
    t.obstacles.push_back(mesh_obstacle(link4, 1.0, "a"));
    t.obstacles.push_back(mesh_obstacle(link4, 1.4, "b"));      // the same object
    t.obstacles.push_back(mesh_obstacle(link4_copy, 1.8, "c")); // another, same geometry
    t.obstacles.push_back(mesh_obstacle(tetra_ptr, 2.2, "d"));
    const apps::view_run run{"t-object", "pca", "strict", "full", "solved", 7, true, true};
    const auto j = apps::view_json(t, run, {t.init, t.goal}, nullptr, 0.05);
    CHECK(j["format"] == "pcaprm-view/2");
    const auto& shapes = j["scene"]["shapes"];
    REQUIRE(shapes.size() == first + 4 + 1);
    REQUIRE(j["meshes"].size() == 2); // link4 once, whatever the object; the tetrahedron
    for (std::size_t i = first; i < first + 3; ++i) {
        CHECK(shapes[i]["shape"] == "mesh");
        CHECK(shapes[i]["mesh"] == 0);
        CHECK_FALSE(shapes[i].contains("vertices"));
    }
    CHECK(shapes[first + 3]["mesh"] == 1);

    for (const auto& [m, entry] : {std::pair{link4, j["meshes"][0]}, {tetra_ptr, j["meshes"][1]}}) {
        const auto& v = entry["vertices"];
        const auto& tri = entry["triangles"];
        REQUIRE(v.size() % 3 == 0);
        REQUIRE(tri.size() % 3 == 0);
        const std::size_t nv = v.size() / 3;
        // The distinct corners (after the rounding) of the triangles that are not degenerate.
        std::set<std::array<long long, 3>> distinct;
        std::vector<std::array<std::uint32_t, 3>> kept;
        for (const auto& x : m->triangles) {
            const auto a = micrometres(m->vertices[x[0]]), b = micrometres(m->vertices[x[1]]),
                       c = micrometres(m->vertices[x[2]]);
            if (a == b || b == c || a == c) continue;
            distinct.insert(a);
            distinct.insert(b);
            distinct.insert(c);
            kept.push_back(x);
        }
        CHECK(nv == distinct.size());
        std::set<std::array<long long, 3>> written;
        for (std::size_t i = 0; i < nv; ++i)
            written.insert(micrometres(file_vertex(entry, i)));
        CHECK(written.size() == nv); // no two the same
        // Every triangle kept, in order, at the original's three points (within the rounding).
        REQUIRE(tri.size() == 3 * kept.size());
        double worst = 0.0;
        for (std::size_t i = 0; i < kept.size(); ++i)
            for (std::size_t c = 0; c < 3; ++c) {
                const auto idx = tri[3 * i + c].get<std::size_t>();
                REQUIRE(idx < nv);
                worst = std::max(worst, (file_vertex(entry, idx) - m->vertices[kept[i][c]]).norm());
            }
        CHECK(worst <= std::sqrt(3.0) * 0.5e-6 + 1e-12);
    }
    CHECK(j["meshes"][1]["vertices"].size() == 3 * 4);  // the tetrahedron's 4 corners
    CHECK(j["meshes"][1]["triangles"].size() == 3 * 4); // the degenerate one dropped
    CHECK(j["meshes"][0]["vertices"].size() < 3 * 900 / 4);

    // The same file in pcaprm-view/1's encoding (each shape's triangles inline) is larger.
    auto old = j;
    old.erase("meshes");
    for (std::size_t i = first; i < first + 4; ++i) {
        auto& s = old["scene"]["shapes"][i];
        const auto& m = i < first + 3 ? *link4 : tetra;
        s.erase("mesh");
        s.update(inline_mesh(m));
    }
    const std::size_t now = j.dump().size(), before = old.dump().size();
    const std::size_t meshes_now = j["meshes"].dump().size();
    std::size_t meshes_before = 0;
    for (std::size_t i = first; i < first + 4; ++i)
        meshes_before += inline_mesh(i < first + 3 ? *link4 : tetra).dump().size();
    MESSAGE("meshes " << meshes_before << " -> " << meshes_now << " bytes, file " << before
                      << " -> " << now);
    CHECK(3 * meshes_now < meshes_before);
    CHECK(now < before);
}

TEST_CASE("mesh_table: a mesh smaller than the rounding is an empty entry, the same object once") {
    geometry::triangle_mesh tiny;
    tiny.vertices = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2e-7, 0, 0),
                     Eigen::Vector3d(0, 2e-7, 0)};
    tiny.triangles = {{0, 1, 2}};
    apps::view_detail::mesh_table table;
    CHECK(table.index_of(tiny) == 0);
    CHECK(table.index_of(tiny) == 0);
    REQUIRE(table.entries().size() == 1);
    CHECK(table.entries()[0].vertices.empty());
    CHECK(table.entries()[0].triangles.empty());
    CHECK(table.to_json() == nlohmann::json::parse(R"([{"vertices": [], "triangles": []}])"));
}
