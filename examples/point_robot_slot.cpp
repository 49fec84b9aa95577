// The README's usage example: plan with the adaptive PCA-based PRM for a point robot in a 6-D unit
// cube whose goal sits at the closed end of a narrow oblique slot, then with a baseline.
#include <cstdio>
#include <random>

#include <pcaprm/pcaprm.hpp>
#include <pcaprm/scenarios/oblique_slot.hpp>

int main() {
    constexpr int D = 6;
    using Q = Eigen::Matrix<double, D, 1>;
    const auto space = pcaprm::box_space<D>::unit_cube();
    pcaprm::scenarios::oblique_slot<D> world(D, {.narrow_dims = D - 1}); // the collision checker

    pcaprm::region_prm_parameters params;
    params.delta_r = 0.15; // R_S: where the PCA set S is collected
    params.delta_i = 0.05; // I_S, and the growth step of M_S
    params.resolution = 0.005;

    // The sampler in the V_S slot is a template argument: swap pca_sampling for a baseline.
    pcaprm::region_prm pca(space, world, pcaprm::ball_regions<Q>{}, pcaprm::pca_sampling<D>{},
                           params);
    pcaprm::region_prm gauss(space, world, pcaprm::ball_regions<Q>{},
                             pcaprm::gaussian_sampling<D>{Q::Constant(0.03)}, params);

    for (auto* name : {"pca", "gaussian"}) {
        std::mt19937_64 rng(1); // every draw comes from this engine: same seed, same result
        const auto r = name[0] == 'p' ? pca.solve(world.start(), world.goal(), rng)
                                      : gauss.solve(world.start(), world.goal(), rng);
        std::printf("%-8s %-16s samples %6zu  nodes %5zu  waypoints %3zu  %.4f s\n", name,
                    pcaprm::to_string(r.status), r.samples, r.nodes, r.path.size(), r.time_s);
    }
}
