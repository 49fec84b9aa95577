#pragma once
// A grasp task of the TX90 + SAH hand-arm system as data: the world-placed primitive obstacles,
// the robot base placement, the query in the 11 controls and the planner parameters. Metres and
// radians. The tasks themselves are files (data/tasks/*.json, docs/scene-format.md), read by
// pcaprm::apps::load_task / load_scene: the paper's T-object and yellow-can scenes (Rosell et al.,
// Autonomous Robots 2013) are there, with their sources, and nowhere else.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "../geometry/shapes.hpp"
#include "../geometry/triangle_mesh.hpp"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace pcaprm::tasks {

// ---------------------------------------------------------------------------------------------
// Data types

// An obstacle's shape: the one shape vocabulary (geometry/shapes.hpp). Scene files have boxes,
// cylinders, spheres and meshes; a capsule obstacle made in code is placed like a cylinder.
using obstacle_kind = geometry::shape_kind;

using geometry::to_string; // an obstacle's shape name: "box", "cylinder", ...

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
    // Mesh: the triangles in the obstacle's frame (shared by copies of the task; dims unused).
    std::shared_ptr<const geometry::triangle_mesh> mesh;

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

// Paper, Table 1 / section 5: delta_R 150, delta_I 50, k_VS 10, k_MS 1, 40,000 samples.
inline constexpr planner_params paper_params{0.150, 0.050, 10, 1, 40000, 10, 3.0};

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
    std::string source;           // where the task comes from (a scene file's reference)
};

// A scene's obstacles as collision primitives (world poses), in order.
[[nodiscard]] inline std::vector<geometry::primitive>
scene_primitives(const std::vector<obstacle>& obstacles) {
    std::vector<geometry::primitive> out;
    out.reserve(obstacles.size());
    for (const auto& o : obstacles) {
        switch (o.kind) {
        case obstacle_kind::box:
            out.push_back(geometry::primitive::box(o.dims, o.pose(), o.name));
            break;
        case obstacle_kind::cylinder:
            out.push_back(geometry::primitive::cylinder(o.dims.x(), o.dims.z(), o.pose(), o.name));
            break;
        case obstacle_kind::capsule:
            out.push_back(geometry::primitive::capsule(o.dims.x(), o.dims.z(), o.pose(), o.name));
            break;
        case obstacle_kind::sphere:
            out.push_back(geometry::primitive::sphere(o.dims.x(), o.centre, o.name));
            break;
        case obstacle_kind::mesh:
            out.push_back(geometry::primitive::triangles(o.mesh, o.pose(), o.name));
            break;
        }
    }
    return out;
}

} // namespace pcaprm::tasks
