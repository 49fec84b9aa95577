// Must not compile: discrete_motion_validator keeps a pointer to its space.
#include <pcaprm/pcaprm.hpp>

struct free_world {
    bool is_valid(const Eigen::Vector2d&) const { return true; }
};

int main() {
    free_world w;
    pcaprm::discrete_motion_validator mv(pcaprm::box_space<2>::unit_cube(), w, 0.01);
    (void)mv;
}
