// Downstream use of the urdf component: a two-link arm written to a file, read back, its tip.
#include <pcaprm/urdf/tip_ik.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

int main() {
    const auto path = std::filesystem::temp_directory_path() / "pcaprm_consumer_arm.urdf";
    std::ofstream(path) << R"(<robot name="arm">
  <link name="base"/>
  <link name="upper"><collision><geometry><box size="1 0.1 0.1"/></geometry></collision></link>
  <link name="tip"/>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="end" type="fixed">
    <parent link="upper"/><child link="tip"/><origin xyz="1 0 0"/>
  </joint>
</robot>
)";
    pcaprm::robots::urdf_robot_options o;
    o.urdf = path;
    const auto arm = pcaprm::robots::load_urdf_robot(o);
    std::mt19937_64 rng(1);
    const auto q = pcaprm::robots::solve_tip(arm, Eigen::Vector3d(0, 1, 0), std::nullopt,
                                             Eigen::VectorXd::Zero(1), rng);
    std::filesystem::remove(path);
    const bool ok = arm.dimension() == 1 && arm.tip_name() == "tip" && q &&
                    std::abs((*q)[0] - std::acos(0.0)) < 1e-3;
    return ok ? 0 : 1;
}
