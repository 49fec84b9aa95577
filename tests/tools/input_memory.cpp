// Peak memory of reading one input file, as a multiple of its size (issue 19, item 2):
//
//   input_memory scene FILE [MAX_RATIO]   apps::load_scene (read, duplicate-key check, parse)
//   input_memory mesh FILE [MAX_RATIO]    geometry::load_mesh (OBJ or STL)
//
// Prints "scene FILE: N bytes, peak RSS +M bytes over the start: R x the file" (getrusage's
// ru_maxrss, the process's high-water mark, minus its value before reading). Exit code 1 if R is
// above MAX_RATIO, 2 if the file is refused. docs/benchmarks.md, "Reading inputs", has the
// numbers measured near the size limits; the CTests input_memory_* run it on generated files.
#include <pcaprm/apps/scene_file.hpp>
#include <pcaprm/geometry/triangle_mesh.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <sys/resource.h>

namespace {
long peak_kb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss; // KB on Linux
}
} // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: input_memory scene|mesh FILE [MAX_RATIO]\n");
        return 2;
    }
    const std::string kind = argv[1], file = argv[2];
    const double max_ratio = argc > 3 ? std::atof(argv[3]) : 0.0;
    const long before = peak_kb();
    std::size_t items = 0;
    try {
        if (kind == "scene") {
            items = pcaprm::apps::load_scene(file).task.obstacles.size();
        } else if (kind == "mesh") {
            items = pcaprm::geometry::load_mesh(file).triangles.size();
        } else {
            std::fprintf(stderr, "unknown kind '%s' (scene or mesh)\n", kind.c_str());
            return 2;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
    }
    const long after = peak_kb();
    const auto bytes = std::filesystem::file_size(file);
    const double rise = 1024.0 * static_cast<double>(after - before);
    const double ratio = rise / static_cast<double>(bytes);
    std::printf("%s %s: %ju bytes, %zu %s, peak RSS +%.0f bytes over the start: %.2f x the file\n",
                kind.c_str(), file.c_str(), static_cast<std::uintmax_t>(bytes), items,
                kind == "scene" ? "obstacles" : "triangles", rise, ratio);
    return max_ratio > 0.0 && ratio > max_ratio ? 1 : 0;
}
