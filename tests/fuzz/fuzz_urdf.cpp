// Fuzz target: the URDF + SRDF loader (include/pcaprm/urdf/urdf_robot.hpp, srdf.hpp) on any
// bytes: the input is a URDF, optionally followed by the line "--SRDF--" and an SRDF; they are
// written to robot.urdf and robot.srdf in a folder of this process and loaded (the group "arm"
// when the SRDF has one, else every movable joint).
//
// Invariants: a bad file is a pcaprm::error and nothing else (urdfdom's and tinyxml2's failures
// included; no crash, no sanitizer report, no hang); a robot loaded has at least one joint, finite
// limits lower <= upper, self pairs naming two distinct links, named states within the limits, and
// finite link frames at its limits' midpoint.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <pcaprm/urdf/urdf_robot.hpp>

#include "fuzz_input.hpp"

namespace {

namespace fs = std::filesystem;
namespace robots = pcaprm::robots;

const fs::path& folder() {
    static const fs::path f = [] {
        auto p = fs::temp_directory_path() / ("pcaprm_fuzz_urdf_" + std::to_string(::getpid()));
        fs::create_directories(p);
        return p;
    }();
    return f;
}

void write(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << text;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run(data, size, [&](fuzz::input&) {
        const std::string bytes(reinterpret_cast<const char*>(data), size);
        const std::string mark = "\n--SRDF--\n";
        const auto at = bytes.find(mark);
        robots::urdf_robot_options o;
        o.urdf = folder() / "robot.urdf";
        write(o.urdf, bytes.substr(0, at));
        if (at != std::string::npos) {
            o.srdf = folder() / "robot.srdf";
            const std::string srdf = bytes.substr(at + mark.size());
            write(*o.srdf, srdf);
            if (srdf.find("<group name=\"arm\"") != std::string::npos) o.group = "arm";
        }
        fuzz::note(bytes.size(), " bytes, srdf ", o.srdf ? "yes" : "no", ", group '", o.group, "'");
        std::optional<robots::urdf_robot> r;
        const auto e = fuzz::catch_error([&] { r.emplace(robots::load_urdf_robot(o)); });
        if (e) {
            fuzz::note("refused: ", e->what);
            FUZZ_CHECK(e->what.find("robot.") != std::string::npos, "error_names_the_file");
            return;
        }
        FUZZ_CHECK(r->dimension() >= 1, "has_joints");
        const Eigen::VectorXd lo = r->lower(), hi = r->upper();
        FUZZ_CHECK(lo.allFinite() && hi.allFinite(), "finite_limits");
        FUZZ_CHECK((lo.array() <= hi.array()).all(), "ordered_limits");
        for (const auto& p : r->self_collision_pairs())
            FUZZ_CHECK(p.a != p.b && p.a < r->link_count() && p.b < r->link_count(),
                       "self_pair_links");
        for (const auto& name : r->named_states()) {
            const Eigen::VectorXd q = r->named_state(name);
            FUZZ_CHECK((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all(),
                       "named_state_within_limits");
        }
        robots::urdf_robot::frames_type frames;
        r->link_frames(0.5 * (lo + hi), frames);
        for (const auto& f : frames)
            FUZZ_CHECK(f.matrix().allFinite(), "finite_frames");
    });
}
