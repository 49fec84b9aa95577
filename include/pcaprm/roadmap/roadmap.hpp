#pragma once
// The PRM roadmap: a Boost.Graph adjacency_list with bundled properties, a neighbour index over
// the same vertices, and incremental connected components with boost::disjoint_sets (the idiom of
// OMPL's PRM). Implements PRM-ADD, CONN-COMP and PRM-SOLVE of Section 4.3:
//  * add(q, motion):  insert q, connect it to its k nearest neighbours (within max_edge_length)
//                     whose straight segment is free; neighbours already in q's component are
//                     skipped unless connect_same_component (saves motion checks; the paths of a
//                     forest are shortcut afterwards if wanted). With deferred_motion the edges
//                     are lazy: unchecked, and the components count them (Lazy PRM);
//  * same_component(u, v), component_members(v): the incremental components;
//  * solve(u, v):     A* on the roadmap with the space's distance as admissible heuristic.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/astar_search.hpp>
#include <boost/pending/disjoint_sets.hpp>

#include "../neighbors/neighbor_index.hpp"
#include "../space/configuration_space.hpp"
#include "../validity/motion_validator.hpp"
#include "roadmap_parameters.hpp"

namespace pcaprm {

template <class Q>
struct roadmap_vertex {
    Q q;
    std::size_t rank = 0;   // disjoint_sets storage, as bundled properties so the property maps
    std::size_t parent = 0; // survive vertex-vector growth
};
struct roadmap_edge {
    double length = 0.0;
    bool verified = false; // re-checked at the final-path resolution
    bool checked = true;   // motion-checked at the planning resolution (false: a lazy edge)
};

// Lazy edges (roadmap_edge::checked false), to be checked when a path needs them
// (edge_evaluation::lazy): add() and connect() with one of these make them.
//  * deferred_motion: checks nothing (Lazy PRM);
//  * screened_motion: a coarser validator screens the edge first (most colliding edges fail
//    there in a few checks), and only edges that pass are made.
struct deferred_motion {
    static constexpr bool defers = true;
    template <class Q>
    [[nodiscard]] constexpr bool is_valid(const Q&, const Q&) const noexcept {
        return true;
    }
};
template <class Motion>
struct screened_motion {
    static constexpr bool defers = true;
    Motion* screen;
    template <class Q>
    [[nodiscard]] bool is_valid(const Q& a, const Q& b) {
        return screen->is_valid(a, b);
    }
};
template <class M>
inline constexpr bool defers_motion_v = requires {
    requires M::defers;
};

template <configuration_space Space, neighbor_index<configuration_t<Space>> Index>
class roadmap {
public:
    using configuration = configuration_t<Space>;
    using graph_type = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                                             roadmap_vertex<configuration>, roadmap_edge>;
    using vertex = typename boost::graph_traits<graph_type>::vertex_descriptor;

    roadmap(const Space& space, roadmap_parameters params)
        : space_(&space), params_(params), index_(space.dim()),
          components_(boost::get(&roadmap_vertex<configuration>::rank, graph_),
                      boost::get(&roadmap_vertex<configuration>::parent, graph_)) {
        if (params_.neighbors == 0)
            throw error(errc::invalid_parameter, "roadmap needs k >= 1 neighbours");
        if (!(params_.max_edge_length > 0.0)) // +inf (the default) means no threshold
            throw error(errc::non_positive_radius, "roadmap max_edge_length must be > 0 (or inf)");
    }
    roadmap(const Space&&, roadmap_parameters) = delete; // keeps a pointer to the space
    roadmap(const roadmap&) = delete;                    // the disjoint-sets maps point into graph_
    roadmap& operator=(const roadmap&) = delete;

    // A vertex with no edges (start and goal are added like this).
    vertex add_vertex(const configuration& q) {
        const vertex v = boost::add_vertex(roadmap_vertex<configuration>{q, 0, 0}, graph_);
        [[maybe_unused]] const std::size_t id = index_.add(q);
        components_.make_set(v);
        members_.push_back({v});
        return v;
    }

    // PRM-ADD: insert q and connect it.
    template <motion_validator<configuration> Motion>
    vertex add(const configuration& q, Motion& motion) {
        index_.k_nearest(q, params_.neighbors, scratch_);
        const vertex v = add_vertex(q);
        for (const neighbor& n : scratch_) {
            if (n.distance > params_.max_edge_length) break;
            const auto u = static_cast<vertex>(n.id);
            if (!params_.connect_same_component && same_component(u, v)) continue;
            if (!motion.is_valid(graph_[u].q, q)) continue;
            boost::add_edge(u, v, roadmap_edge{n.distance, false, !defers_motion_v<Motion>},
                            graph_);
            merge(u, v);
        }
        return v;
    }

    // Try one edge u-v (skipped if already connected); true if it was added.
    template <motion_validator<configuration> Motion>
    bool connect(vertex u, vertex v, Motion& motion) {
        if (same_component(u, v) || !motion.is_valid(graph_[u].q, graph_[v].q)) return false;
        boost::add_edge(u, v,
                        roadmap_edge{space_->distance(graph_[u].q, graph_[v].q), false,
                                     !defers_motion_v<Motion>},
                        graph_);
        merge(u, v);
        return true;
    }

    [[nodiscard]] bool same_component(vertex a, vertex b) {
        return components_.find_set(a) == components_.find_set(b);
    }
    // All vertices of v's component (for "a random node of the goal's component").
    [[nodiscard]] const std::vector<vertex>& component_members(vertex v) {
        return members_[components_.find_set(v)];
    }
    // The same through a const roadmap (e.g. a visitor's): follows the parents without path
    // compression.
    [[nodiscard]] const std::vector<vertex>& component_members(vertex v) const {
        while (graph_[v].parent != v)
            v = graph_[v].parent;
        return members_[v];
    }

    // PRM-SOLVE: the vertices of the shortest roadmap path from a to b, if one exists.
    [[nodiscard]] std::optional<std::vector<vertex>> solve(vertex a, vertex b) {
        if (!same_component(a, b)) return std::nullopt;
        const std::size_t n = boost::num_vertices(graph_);
        pred_.resize(n);
        dist_.resize(n);
        const configuration& target = graph_[b].q;
        auto heuristic = [&](vertex v) { return space_->distance(graph_[v].q, target); };
        try {
            boost::astar_search(graph_, a, heuristic_fn<decltype(heuristic)>{heuristic},
                                boost::predecessor_map(pred_.data())
                                    .distance_map(dist_.data())
                                    .weight_map(boost::get(&roadmap_edge::length, graph_))
                                    .visitor(stop_at{b}));
        } catch (const found&) {
        }
        // A* sets pred[v] = v for every vertex it did not reach (and its "infinite" distance is
        // DBL_MAX, not inf): an unreached goal is a fixed point of pred.
        if (a != b && pred_[b] == b) return std::nullopt;
        std::vector<vertex> path;
        for (vertex v = b; v != a; v = pred_[v])
            path.push_back(v);
        path.push_back(a);
        std::reverse(path.begin(), path.end());
        return path;
    }

    // The configurations along a vertex path.
    [[nodiscard]] std::vector<configuration> configurations(const std::vector<vertex>& path) const {
        std::vector<configuration> qs;
        qs.reserve(path.size());
        for (vertex v : path)
            qs.push_back(graph_[v].q);
        return qs;
    }

    // Final-path verification support: edges found invalid at a finer resolution are removed.
    [[nodiscard]] roadmap_edge& edge(vertex u, vertex v) {
        return graph_[boost::edge(u, v, graph_).first];
    }
    void remove_edge(vertex u, vertex v) { boost::remove_edge(u, v, graph_); }

    [[nodiscard]] std::size_t num_vertices() const noexcept { return boost::num_vertices(graph_); }
    [[nodiscard]] std::size_t num_edges() const noexcept { return boost::num_edges(graph_); }
    [[nodiscard]] const configuration& operator[](vertex v) const noexcept { return graph_[v].q; }
    [[nodiscard]] const graph_type& graph() const noexcept { return graph_; }
    [[nodiscard]] const Index& index() const noexcept { return index_; }

private:
    struct found {};
    struct stop_at : boost::default_astar_visitor {
        vertex goal;
        explicit stop_at(vertex g) : goal(g) {}
        void examine_vertex(vertex v, const graph_type&) const {
            if (v == goal) throw found{};
        }
    };
    template <class F>
    struct heuristic_fn : boost::astar_heuristic<graph_type, double> {
        F f;
        explicit heuristic_fn(F fn) : f(std::move(fn)) {}
        double operator()(vertex v) const { return f(v); }
    };

public:
    void rebuild_components() {
        const std::size_t n = boost::num_vertices(graph_);
        for (std::size_t v = 0; v < n; ++v)
            components_.make_set(static_cast<vertex>(v));
        for (auto& m : members_)
            std::vector<vertex>().swap(m);
        for (std::size_t v = 0; v < n; ++v)
            members_[v].push_back(static_cast<vertex>(v));
        for (auto [e, end] = boost::edges(graph_); e != end; ++e)
            merge(boost::source(*e, graph_), boost::target(*e, graph_));
    }

private:
    void merge(vertex a, vertex b) {
        const vertex ra = components_.find_set(a), rb = components_.find_set(b);
        if (ra == rb) return;
        components_.link(ra, rb);
        const vertex root = components_.find_set(ra);
        const vertex other = root == ra ? rb : ra;
        auto& into = members_[root];
        auto& from = members_[other];
        if (into.size() < from.size()) into.swap(from); // append the smaller: O(n log n) overall
        into.insert(into.end(), from.begin(), from.end());
        std::vector<vertex>().swap(from);
    }

    using rank_map =
        typename boost::property_map<graph_type,
                                     std::size_t roadmap_vertex<configuration>::*>::type;

    const Space* space_;
    roadmap_parameters params_;
    graph_type graph_;
    Index index_;
    boost::disjoint_sets<rank_map, rank_map> components_;
    std::vector<std::vector<vertex>> members_; // members_[root]: the component's vertices
    std::vector<neighbor> scratch_;
    std::vector<vertex> pred_;
    std::vector<double> dist_;
};

} // namespace pcaprm
