// Must NOT compile: a space without distance() used in a planner. The CTest check asserts that
// the compiler's message names the missing requirement (s.distance(a, b)).
#include <pcaprm/pcaprm.hpp>

struct line_without_distance {
    using configuration = Eigen::Matrix<double, 1, 1>;
    static constexpr int dimension = 1;
    std::size_t dim() const { return 1; }
    configuration lower() const { return configuration::Zero(); }
    configuration upper() const { return configuration::Ones(); }
    configuration interpolate(const configuration& a, const configuration&, double) const { return a; }
};
struct free_everywhere {
    bool is_valid(const Eigen::Matrix<double, 1, 1>&) { return true; }
};

int main() {
    using Q = Eigen::Matrix<double, 1, 1>;
    pcaprm::region_prm<line_without_distance, free_everywhere, pcaprm::ball_regions<Q>,
                       pcaprm::growth_region_sampling>* planner = nullptr;
    (void)planner;
}
