#pragma once
// The paper's benchmark tasks as data (Rosell et al., "Path planning for grasping operations using
// an adaptive PCA-based sampling method", Autonomous Robots 2013): the world-placed primitive
// obstacles, the robot base placement, the reference query in the 11 controls of the TX90 + SAH
// model and the planner parameters. Metres and radians.
//
// Source of every number: the Kautham problem files TX90_RHand_PCA_Shelf_T_twoCans.xml,
// TX90_RHand_PCA_Shelf_T_threeCans.xml, TX90_RHand_PCA_TableSevenCans.xml and the obstacle files
// sceneRevistaICRA09{,-exhaustive}.iv, shelf.wrl, t.iv, stick.iv (iocroblab/kautham, branch
// KauthamPublic, commit 1b621d8a, demos/IOC_demos/HandArmPRMPCA_AURO2013). The tables below keep
// the files' millimetres and degrees; the task builders convert.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pcaprm::tasks {

// ---------------------------------------------------------------------------------------------
// Data types

enum class obstacle_kind { box, cylinder, sphere };

[[nodiscard]] constexpr const char* to_string(obstacle_kind k) noexcept {
    switch (k) {
    case obstacle_kind::box:
        return "box";
    case obstacle_kind::cylinder:
        return "cylinder";
    case obstacle_kind::sphere:
        return "sphere";
    }
    return "unknown";
}

// A world-placed primitive. Box: `dims` are the full side lengths along its local x, y, z.
// Cylinder: dims.x() is the radius, dims.z() the height, axis along local z (dims.y() unused).
// Sphere: dims.x() is the radius. Orientation: `angle` [rad] about the unit `axis` (the paper's
// scenes are upright: rotations about z).
struct obstacle {
    obstacle_kind kind = obstacle_kind::box;
    Eigen::Vector3d dims = Eigen::Vector3d::Zero();
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double angle = 0.0;
    std::string name;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();

    [[nodiscard]] Eigen::Matrix3d rotation() const {
        return Eigen::AngleAxisd(angle, axis).matrix();
    }
    [[nodiscard]] Eigen::Isometry3d pose() const {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.translation() = centre;
        t.linear() = rotation();
        return t;
    }
};

// Robot base placement in the world: translation plus rotation about z.
struct base_pose {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double yaw = 0.0;

    [[nodiscard]] Eigen::Isometry3d isometry() const {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.translation() = position;
        t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix();
        return t;
    }
};

// Planner parameters of a task. Distances are wrist (flange) position distances in metres.
struct planner_params {
    double delta_r = 0.150;    // distance to the goal wrist that switches I_S on (delta_R)
    double delta_i = 0.050;    // radius of the wrist ball sampled around goal nodes (delta_I)
    int k_vs = 10;             // samples per iteration in the "very small" region V_S
    int k_ms = 1;              // samples per iteration in the medium region M_S
    int max_samples = 40000;   // collision-checked samples before giving up
    int neighbours = 10;       // k nearest neighbours tried per new node
    double lambda_sigma = 3.0; // half-width of the PCA sampling box, in standard deviations
};

// The 11 controls of the TX90 + SAH model: 6 arm controls then the thumb rotation and the 4 PMDs,
// each in [0, 1] (same type as pcaprm::robots::tx90_sah::configuration).
using controls = Eigen::Matrix<double, 11, 1>;

struct task {
    std::string name;
    base_pose base;
    std::vector<obstacle> obstacles;
    controls init = controls::Constant(0.5);
    controls goal = controls::Constant(0.5);
    // Flange ("wrist") positions of init and goal, for cross-checking the kinematics
    // (hand-arm reference, section 4/5 [derived]).
    Eigen::Vector3d init_flange = Eigen::Vector3d::Zero();
    Eigen::Vector3d goal_flange = Eigen::Vector3d::Zero();
    planner_params paper;         // the paper's text and Table 1
    planner_params original_file; // the Kautham problem file's values
};

// ---------------------------------------------------------------------------------------------
// Tables (millimetres, degrees, as in the files)

namespace detail {

struct box_mm {
    double cx, cy, cz; // centre
    double sx, sy, sz; // full side lengths
    std::string_view name;
};

struct can_mm {
    double cx, cy, cz;
    std::string_view name;
};

inline constexpr double mm = 1e-3;
inline constexpr double deg = std::numbers::pi / 180.0;

// can.wrl / cangoal.wrl: vertical cylinders (the files rotate them 90 deg about x to stand up).
inline constexpr double can_radius = 31.7;
inline constexpr double can_height = 120.65;

// Floor plate, shared by both scenes: sceneRevistaICRA09{,-exhaustive}.iv, Cube 1500 x 2500 x 10
// at (-750, 1250, -11).
inline constexpr box_mm floor_plate{-750.0, 1250.0, -11.0, 1500.0, 2500.0, 10.0, "floor"};

// Shelf (shelf.wrl placed by sceneRevistaICRA09-exhaustive.iv at (-50, 1160, 0)). The file's
// rotation maps the shelf's depth axis to world +y, its height axis to +z and its width axis to -x,
// composed with a small yaw: world y of the depth axis = (0.0179, 0.9998), i.e. -1.026 deg about z
// through the corner (-50, 1160, 0). We keep that yaw (hand-arm-model.md section 4 neglects it): it
// moves the shelf front by ~9 mm at the T's x. Parts below are in the untilted shelf frame
// (origin at that corner, world-aligned axes): x in [-1050, 0], y in [0, 380] (depth).
inline constexpr double shelf_corner_x = -50.0, shelf_corner_y = 1160.0;
inline constexpr double shelf_yaw_deg = -1.026;
inline constexpr std::array<box_mm, 7> shelf_parts{{
    // side panels: width-axis slabs [0, 55] and [995, 1050] of shelf.wrl, full height 1900
    {-27.5, 190.0, 950.0, 55.0, 380.0, 1900.0, "shelf-side-right"},
    {-1022.5, 190.0, 950.0, 55.0, 380.0, 1900.0, "shelf-side-left"},
    // boards: height-axis slabs of shelf.wrl, spanning the full width
    {-525.0, 190.0, 27.5, 1050.0, 380.0, 55.0, "shelf-board-0"},
    {-525.0, 190.0, 487.5, 1050.0, 380.0, 60.0, "shelf-board-1"},
    {-525.0, 190.0, 950.0, 1050.0, 380.0, 60.0, "shelf-board-2"},
    {-525.0, 190.0, 1412.5, 1050.0, 380.0, 60.0, "shelf-board-3"},
    {-525.0, 190.0, 1872.5, 1050.0, 380.0, 55.0, "shelf-board-4"},
}};

// t.iv scaled 4 and rotated 90 deg about x, placed at (-570, 1280, 810): a Cube 50 x 10 x 10 (the
// bar, 200 x 40 x 40) and a Cylinder r 5, h 75 at local y -35 (the stem: r 20, h 300, centred
// 140 below the bar centre).
inline constexpr box_mm t_bar{-570.0, 1280.0, 810.0, 200.0, 40.0, 40.0, "t-bar"};
inline constexpr double t_stem_x = -570.0, t_stem_y = 1280.0, t_stem_z = 670.0;
inline constexpr double t_stem_radius = 20.0, t_stem_height = 300.0;

inline constexpr std::array<can_mm, 2> shelf_cans{{
    {-350.0, 1200.0, 580.0, "can-right"},
    {-750.0, 1200.0, 580.0, "can-left"},
}};
// TX90_RHand_PCA_Shelf_T_threeCans.xml adds a can behind the T.
inline constexpr can_mm shelf_third_can{-550.0, 1375.0, 580.0, "can-back"};

// TX90_RHand_PCA_TableSevenCans.xml / sceneRevistaICRA09.iv: the table (Cube 500^3, rotated
// 90 deg about z, which changes nothing for a cube).
inline constexpr box_mm table{-500.0, 1150.0, 250.0, 500.0, 500.0, 500.0, "table"};
inline constexpr std::array<can_mm, 7> table_cans{{
    {-470.0, 1100.0, 560.0, "yellow-can"}, // cangoal.wrl: the can to grasp
    {-470.0, 1100.0, 680.0, "can-on-yellow"},
    {-350.0, 1180.0, 680.0, "can-2-top"},
    {-350.0, 1180.0, 560.0, "can-2"},
    {-280.0, 1000.0, 560.0, "can-3"},
    {-490.0, 950.0, 560.0, "can-4"},
    {-490.0, 950.0, 680.0, "can-4-top"},
}};
// stick.iv (Cube 50 x 10 x 10) scaled 3, rotated 35 deg about z, at (-400, 1140, 755).
inline constexpr box_mm stick{-400.0, 1140.0, 755.0, 150.0, 30.0, 30.0, "stick"};
inline constexpr double stick_yaw_deg = 35.0;

// Queries: <Init>/<Goal> of the problem files (identical in the two- and three-can files).
inline constexpr std::array<double, 11> t_init{0.256, 0.333, 0.969, 0.462, 0.467, 0.703,
                                               0.708, 0.5,   0.0,   0.5,   0.5};
inline constexpr std::array<double, 11> t_goal{0.274, 0.591, 0.797, 0.487, 0.333, 0.668,
                                               0.4,   0.851, 0.743, 1.0,   0.5};
inline constexpr std::array<double, 11> can_init{0.373, 0.359, 0.969, 0.332, 0.6,  0.837,
                                                 1.0,   0.5,   0.0,   0.698, 0.881};
inline constexpr std::array<double, 11> can_goal{0.271, 0.597, 0.81,  0.477, 0.304, 0.688,
                                                 0.285, 0.589, 0.302, 0.892, 0.529};

[[nodiscard]] inline obstacle make_box(const box_mm& b, double yaw = 0.0) {
    return {obstacle_kind::box, Eigen::Vector3d(b.sx, b.sy, b.sz) * mm,
            Eigen::Vector3d(b.cx, b.cy, b.cz) * mm, yaw, std::string(b.name)};
}

[[nodiscard]] inline obstacle make_can(const can_mm& c) {
    return {obstacle_kind::cylinder, Eigen::Vector3d(can_radius, can_radius, can_height) * mm,
            Eigen::Vector3d(c.cx, c.cy, c.cz) * mm, 0.0, std::string(c.name)};
}

[[nodiscard]] inline controls make_controls(const std::array<double, 11>& a) {
    controls c;
    for (Eigen::Index i = 0; i < 11; ++i)
        c(i) = a[static_cast<std::size_t>(i)];
    return c;
}

// Both problem files place the robot base 180 deg about z.
[[nodiscard]] inline base_pose make_base(double x_mm, double y_mm) {
    return {Eigen::Vector3d(x_mm, y_mm, 0.0) * mm, std::numbers::pi};
}

[[nodiscard]] inline std::vector<obstacle> shelf_scene() {
    std::vector<obstacle> obs;
    obs.push_back(make_box(floor_plate));
    const double yaw = shelf_yaw_deg * deg;
    const Eigen::Rotation2Dd rot(yaw);
    for (const auto& p : shelf_parts) {
        obstacle o = make_box(p, yaw);
        const Eigen::Vector2d c = Eigen::Vector2d(shelf_corner_x, shelf_corner_y) * mm +
                                  rot * (Eigen::Vector2d(p.cx, p.cy) * mm);
        o.centre.head<2>() = c;
        obs.push_back(o);
    }
    obs.push_back(make_box(t_bar));
    obs.push_back({obstacle_kind::cylinder,
                   Eigen::Vector3d(t_stem_radius, t_stem_radius, t_stem_height) * mm,
                   Eigen::Vector3d(t_stem_x, t_stem_y, t_stem_z) * mm, 0.0, "t-stem"});
    for (const auto& c : shelf_cans)
        obs.push_back(make_can(c));
    return obs;
}

// Paper, Table 1 / section 5: delta_R 150, delta_I 50, k_VS 10, k_MS 1, 40,000 samples.
inline constexpr planner_params paper_params{0.150, 0.050, 10, 1, 40000, 10, 3.0};

} // namespace detail

// ---------------------------------------------------------------------------------------------
// The tasks

// Task A: grasp the T-shaped object in the shelf (TX90_RHand_PCA_Shelf_T_twoCans.xml).
[[nodiscard]] inline task t_object() {
    using namespace detail;
    task t;
    t.name = "t-object";
    t.base = make_base(-318.5, 425.1);
    t.obstacles = shelf_scene();
    t.init = make_controls(t_init);
    t.goal = make_controls(t_goal);
    t.init_flange = Eigen::Vector3d(-377.6, 731.9, 731.3) * mm;
    t.goal_flange = Eigen::Vector3d(-487.4, 1163.2, 616.6) * mm;
    t.paper = paper_params;
    // File: Distance Goal 150, Distance Sampling PCA Goal 50, Num Sampling Free PCA 20,
    // Num Sampling Free RW 5, Max. Neighs 20, Max. Samples 2000, Lambda 3.
    t.original_file = {0.150, 0.050, 20, 5, 2000, 20, 3.0};
    return t;
}

// Task A with a third can behind the T (TX90_RHand_PCA_Shelf_T_threeCans.xml).
[[nodiscard]] inline task t_object_three_cans() {
    task t = t_object();
    t.name = "t-object-three-cans";
    t.obstacles.push_back(detail::make_can(detail::shelf_third_can));
    return t;
}

// Task B: grasp the yellow can among six others under a stick (TX90_RHand_PCA_TableSevenCans.xml).
[[nodiscard]] inline task yellow_can() {
    using namespace detail;
    task t;
    t.name = "yellow-can";
    t.base = make_base(-200.5, 230.1);
    t.obstacles.push_back(make_box(floor_plate));
    t.obstacles.push_back(make_box(table));
    for (const auto& c : table_cans)
        t.obstacles.push_back(make_can(c));
    t.obstacles.push_back(make_box(stick, stick_yaw_deg * deg));
    t.init = make_controls(can_init);
    t.goal = make_controls(can_goal);
    t.init_flange = Eigen::Vector3d(-416.0, 467.6, 709.6) * mm;
    t.goal_flange = Eigen::Vector3d(-360.7, 958.0, 578.2) * mm;
    t.paper = paper_params;
    // File: Distance Goal 250, Distance Sampling PCA Goal 30, Num Sampling Free PCA 10,
    // Num Sampling Free RW 1, Max. Neighs 10, Max. Samples 10000, Lambda 3.
    t.original_file = {0.250, 0.030, 10, 1, 10000, 10, 3.0};
    return t;
}

inline constexpr std::array<std::string_view, 3> task_names{"t-object", "t-object-three-cans",
                                                            "yellow-can"};

[[nodiscard]] inline std::optional<task> task_by_name(std::string_view name) {
    if (name == "t-object") return t_object();
    if (name == "t-object-three-cans") return t_object_three_cans();
    if (name == "yellow-can") return yellow_can();
    return std::nullopt;
}

} // namespace pcaprm::tasks
