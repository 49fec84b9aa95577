#pragma once
// The reader of scene files (apps/scene_file.hpp, apps/robot_scene.hpp): every check of a JSON
// value throws with the file and the JSON pointer. Used by their impl/*.ipp only.
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include "pcaprm/apps/scene_file.hpp"

namespace pcaprm::apps::scene_detail {

using json = nlohmann::json;

// A number as people write it: 1.5, 170, -0.1 (6 significant digits).
[[nodiscard]] inline std::string num(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
}

// The reader of one file: every check throws with the file and the JSON pointer.
class reader {
public:
    explicit reader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& at, const std::string& what) const {
        throw error(errc::invalid_parameter, file_ + ": " + (at.empty() ? "/" : at) + ": " + what);
    }

    [[nodiscard]] const json& field(const json& obj, const std::string& at,
                                    const std::string& key) const {
        if (!obj.is_object()) fail(at, "expected an object");
        const auto it = obj.find(key);
        if (it == obj.end()) fail(at, "missing field '" + key + "'");
        return *it;
    }
    // Refuses keys the format does not define (a typo would otherwise be ignored).
    void only(const json& obj, const std::string& at,
              std::initializer_list<const char*> keys) const {
        if (!obj.is_object()) fail(at, "expected an object");
        for (const auto& [k, v] : obj.items()) {
            bool known = false;
            for (const char* x : keys)
                known = known || k == x;
            if (!known) fail(at + "/" + k, "unknown field '" + k + "'");
        }
    }
    [[nodiscard]] double number(const json& v, const std::string& at) const {
        if (!v.is_number()) fail(at, "expected a number, got " + type_name(v));
        const double x = v.get<double>();
        if (!std::isfinite(x)) fail(at, "must be a finite number");
        return x;
    }
    [[nodiscard]] double positive(const json& v, const std::string& at) const {
        const double x = number(v, at);
        if (!(x > 0.0)) fail(at, "must be a finite number > 0, got " + v.dump());
        return x;
    }
    // A length [m], a position's coordinate or a scale: finite and within the geometry bound
    // (geometry::max_geometry_value, 1e6).
    [[nodiscard]] double bounded(const json& v, const std::string& at) const {
        const double x = number(v, at);
        if (!geometry::within_geometry_bounds(x)) fail(at, geometry::geometry_bound_problem(x));
        return x;
    }
    // A size, radius, height or scale: > 0 and within the bound.
    [[nodiscard]] double positive_bounded(const json& v, const std::string& at) const {
        (void)positive(v, at);
        return bounded(v, at);
    }
    // A position: N coordinates within the bound.
    template <int N>
    [[nodiscard]] Eigen::Matrix<double, N, 1> position(const json& v, const std::string& at) const {
        const Eigen::Matrix<double, N, 1> p = vector<N>(v, at);
        for (int i = 0; i < N; ++i)
            (void)bounded(v[static_cast<std::size_t>(i)], at + "/" + std::to_string(i));
        return p;
    }
    [[nodiscard]] std::string text(const json& v, const std::string& at) const {
        if (!v.is_string()) fail(at, "expected a string, got " + type_name(v));
        return v.get<std::string>();
    }
    template <int N>
    [[nodiscard]] Eigen::Matrix<double, N, 1> vector(const json& v, const std::string& at) const {
        if (!v.is_array() || v.size() != static_cast<std::size_t>(N))
            fail(at, "expected an array of " + std::to_string(N) + " numbers" +
                         (v.is_array() ? ", got " + std::to_string(v.size()) : ""));
        Eigen::Matrix<double, N, 1> out;
        for (int i = 0; i < N; ++i)
            out(i) = number(v[static_cast<std::size_t>(i)], at + "/" + std::to_string(i));
        return out;
    }
    // {"axis": [3], "angle": rad | "angle_deg": deg} or {"quaternion_xyzw": [4]}, as axis-angle.
    [[nodiscard]] Eigen::AngleAxisd rotation(const json& v, const std::string& at) const {
        only(v, at, {"axis", "angle", "angle_deg", "quaternion_xyzw"});
        if (v.contains("quaternion_xyzw")) {
            if (v.size() != 1) fail(at, "give either quaternion_xyzw or axis with angle");
            // Scaled by the largest component before the norm: 1e200 * q is q, not inf then
            // "no rotation" (geometry/bounds.hpp).
            const auto q = geometry::normalized_direction<4>(
                vector<4>(v["quaternion_xyzw"], at + "/quaternion_xyzw"));
            if (!q) fail(at + "/quaternion_xyzw", "must not be zero");
            return Eigen::AngleAxisd(Eigen::Quaterniond((*q)(3), (*q)(0), (*q)(1), (*q)(2)));
        }
        // A unit axis (within rounding: the writer's, of an angle-axis read before) is kept as
        // written, so that write -> read -> write gives the same digits; any other is normalized.
        const Eigen::Vector3d written = vector<3>(field(v, at, "axis"), at + "/axis");
        const auto axis =
            std::abs(written.norm() - 1.0) <= 8 * std::numeric_limits<double>::epsilon()
                ? std::optional<Eigen::Vector3d>(written)
                : geometry::normalized_direction<3>(written);
        if (!axis) fail(at + "/axis", "must not be zero");
        if (v.contains("angle") == v.contains("angle_deg"))
            fail(at, "give exactly one of angle [rad] and angle_deg");
        // Degrees convert as the built-in tables do (deg * (pi / 180)).
        const double angle = v.contains("angle") ? number(v["angle"], at + "/angle")
                                                 : number(v["angle_deg"], at + "/angle_deg") *
                                                       (std::numbers::pi / 180.0);
        return Eigen::AngleAxisd(angle, *axis);
    }
    [[nodiscard]] const std::string& file() const noexcept { return file_; }
    // The folder a scene's relative paths (mesh files) start from.
    [[nodiscard]] std::filesystem::path folder() const {
        return std::filesystem::path(file_).parent_path();
    }

private:
    [[nodiscard]] static std::string type_name(const json& v) { return v.type_name(); }
    std::string file_;
};

} // namespace pcaprm::apps::scene_detail
