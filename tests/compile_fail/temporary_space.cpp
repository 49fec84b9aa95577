// Must not compile: the planner keeps a pointer to its space, so a temporary space would dangle
// (AddressSanitizer used to report stack-use-after-scope in in_bounds). The deleted rvalue
// constructor makes it a compile error.
#include <pcaprm/pcaprm.hpp>

struct free_world {
    bool is_valid(const Eigen::Vector2d&) const { return true; }
};

int main() {
    free_world w;
    pcaprm::region_prm planner(pcaprm::box_space<2>::unit_cube(), w,
                               pcaprm::ball_regions<Eigen::Vector2d>{}, pcaprm::pca_sampling<2>{});
    (void)planner;
}
