// Must not compile: a strategy without observe(ctx, q, bool) is refused where the planner is
// declared (class-level constraint), with a message naming the missing requirement.
#include <optional>

#include <pcaprm/pcaprm.hpp>

struct free_world {
    bool is_valid(const Eigen::Vector2d&) const { return true; }
};
struct no_observe {
    template <class Ctx>
    void reset(Ctx&) {}
    template <class Ctx, class Rng>
    std::optional<typename Ctx::configuration> sample(Ctx&, Rng&) {
        return std::nullopt;
    }
};

int main() {
    const auto space = pcaprm::box_space<2>::unit_cube();
    free_world w;
    pcaprm::region_prm planner(space, w, pcaprm::ball_regions<Eigen::Vector2d>{}, no_observe{});
    (void)planner;
}
