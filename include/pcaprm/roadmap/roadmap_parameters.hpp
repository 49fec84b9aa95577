#pragma once
// The roadmap's parameters, apart from the roadmap (roadmap.hpp pulls in Boost.Graph; what only
// names the parameters, e.g. planner/parameters.hpp and the settings registry, needs none of it).
#include <cstddef>
#include <limits>

namespace pcaprm {

struct roadmap_parameters {
    std::size_t neighbors = 10;                                       // k of k-nearest
    double max_edge_length = std::numeric_limits<double>::infinity(); // distance threshold
    bool connect_same_component = false;
};

} // namespace pcaprm
