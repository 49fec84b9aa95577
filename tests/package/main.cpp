// Downstream use of the installed package: a PCA of three points.
#include <pcaprm/pcaprm.hpp>
int main() {
    pcaprm::incremental_covariance<3> acc;
    acc.add(Eigen::Vector3d(0, 0, 0));
    acc.add(Eigen::Vector3d(1, 2, 3));
    acc.add(Eigen::Vector3d(2, 1, 0));
    return pcaprm::pca(acc).sigmas[0] > 0 ? 0 : 1;
}
