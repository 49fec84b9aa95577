// goal_pocket: the shape of the free space near a scene's goal, in configuration space, at goal
// clearances narrowed by apps/narrowing.hpp (docs/narrowness.md, "Why PCA pays on some classes"):
// configurations drawn uniformly in the box goal +- delta (rad) are checked (the planner's
// checker: every self pair, the scene's obstacles), and of the free ones the PCA spectrum is
// taken. Printed per scene and level: the free share, the participation ratio of the spectrum
// (sum l)^2 / sum l^2 (d for free space filling the box in every direction, near 1 for a thin
// tube, near d - 1 for a thin slab) and the number of directions whose standard deviation is
// below a fifth of the largest one (the narrow directions PCA can find). Built on demand:
//
//   cmake --build build --target goal_pocket
//   build/tests/goal_pocket --clearances 2 /tmp/scenes/*.json     (the 70 of docs/narrowness.md)
#include <CLI/CLI.hpp>

#include <pcaprm/apps/narrowing.hpp>
#include <pcaprm/apps/robot_planning.hpp>
#include <pcaprm/apps/scene_file.hpp>

#include <Eigen/Eigenvalues>

#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    namespace apps = pcaprm::apps;
    CLI::App app{"The free space near a scene's goal: free share and PCA spectrum"};
    std::vector<std::string> files;
    std::vector<double> clearances{2.0};
    double delta = 0.15;
    std::size_t samples = 4000;
    std::uint64_t seed = 1;
    app.add_option("scenes", files, "URDF robots' scene files")->required();
    app.add_option("--clearances", clearances, "Goal clearances (mm; 0: as written)")
        ->delimiter(',');
    app.add_option("--delta", delta, "Half-width of the box around the goal (rad)")
        ->capture_default_str();
    app.add_option("--samples", samples, "Configurations per scene and level")
        ->capture_default_str();
    app.add_option("--seed", seed, "Seed")->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    std::printf("%-22s %6s %8s %8s %6s %6s\n", "scene", "mm", "free", "free n", "PR", "narrow");
    for (const auto& f : files) {
        for (const double c : clearances) {
            try {
                auto s = apps::load_scene(f);
                if (c > 0) s = apps::narrow_scene(s, {.clearance = c * 1e-3}, f).scene;
                const auto t = apps::load_robot_task(s);
                auto checker = apps::make_robot_task_checker(t);
                const auto& r = *t.robot;
                const auto n = static_cast<Eigen::Index>(r.dimension());
                std::mt19937_64 rng(seed);
                std::uniform_real_distribution<double> u(-1.0, 1.0);
                std::vector<Eigen::VectorXd> free;
                for (std::size_t i = 0; i < samples; ++i) {
                    Eigen::VectorXd q(n);
                    for (Eigen::Index k = 0; k < n; ++k)
                        q[k] = std::clamp(t.goal[k] + delta * u(rng), r.lower()[k], r.upper()[k]);
                    if (checker.is_valid(q)) free.push_back(q);
                }
                double pr = 0.0;
                int narrow = 0;
                if (free.size() > static_cast<std::size_t>(n)) {
                    Eigen::VectorXd mean = Eigen::VectorXd::Zero(n);
                    for (const auto& q : free)
                        mean += q;
                    mean /= static_cast<double>(free.size());
                    Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(n, n);
                    for (const auto& q : free)
                        cov += (q - mean) * (q - mean).transpose();
                    cov /= static_cast<double>(free.size() - 1);
                    const Eigen::VectorXd l =
                        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(cov).eigenvalues();
                    pr = l.sum() * l.sum() / l.squaredNorm();
                    for (Eigen::Index k = 0; k < n; ++k)
                        narrow += std::sqrt(std::max(0.0, l[k])) < 0.2 * std::sqrt(l.maxCoeff());
                }
                std::printf("%-22s %6g %8.4f %8zu %6.2f %6d\n",
                            std::filesystem::path(f).stem().string().c_str(), c,
                            double(free.size()) / double(samples), free.size(), pr, narrow);
            } catch (const std::exception& e) {
                std::printf("%-22s %6g refused: %s\n",
                            std::filesystem::path(f).stem().string().c_str(), c, e.what());
            }
        }
    }
}
