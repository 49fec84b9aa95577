// Fuzz target: the scene file reader and writer (include/pcaprm/apps/scene_file.hpp): the bytes
// are a scene file's text, read as "fuzz.json" in the working folder.
//
// Invariants: a bad file is a pcaprm::error and nothing else (no other exception, no crash, no
// sanitizer report, no hang); a file read is written back (apps::scene_text) as a text the reader
// accepts, and write -> read -> write gives the same text (TX90 + SAH scenes and URDF robots'
// alike: a URDF robot's part is only read here, not loaded).
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include <pcaprm/apps/scene_file.hpp>

#include "fuzz_input.hpp"

namespace apps = pcaprm::apps;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run(data, size, [&](fuzz::input&) {
        const std::string text(reinterpret_cast<const char*>(data), size);
        apps::scene_file s;
        const auto e = fuzz::catch_error([&] {
            s = apps::parse_scene(apps::scene_detail::parse_scene_text(text, "fuzz.json"),
                                  "fuzz.json");
        });
        if (e) {
            fuzz::note("refused: ", e->what);
            FUZZ_CHECK(e->what.find("fuzz.json") != std::string::npos, "error_names_the_file");
            return;
        }
        const std::string once = apps::scene_text(s);
        fuzz::note("written: ", once);
        apps::scene_file back;
        const auto again = fuzz::catch_error([&] {
            back = apps::parse_scene(apps::scene_detail::parse_scene_text(once, "fuzz.json"),
                                     "fuzz.json");
        });
        FUZZ_CHECK_MSG(!again, "written_scene_reads_back", (again ? again->what : ""));
        const std::string twice = apps::scene_text(back);
        FUZZ_CHECK_MSG(twice == once, "write_read_write_same_text", twice);
        FUZZ_CHECK(back.task.obstacles.size() == s.task.obstacles.size(), "same_obstacles");
        FUZZ_CHECK(back.urdf.has_value() == s.urdf.has_value(), "same_robot_kind");
        if (!s.urdf) {
            FUZZ_CHECK(back.task.init == s.task.init, "same_init");
            FUZZ_CHECK(back.task.goal == s.task.goal, "same_goal");
        }
    });
}
