#pragma once
// Reading a path to check (the planning programs' --verify): a path file of pcaprm's, or a plain
// list of configurations written by another planner.
//
//   auto path = read_path_file("path.json", 7, "positions");   // throws pcaprm::error
//
// Accepted, told apart by the first character that is not white space:
//  * `{`  a pcaprm path file: {"path": [{"<key>": [x1, ..., xn], ...}, ...]} (key "positions" for
//         URDF robots, "controls" for the TX90 + SAH), other fields ignored;
//  * `[`  a JSON array of configurations: [[x1, ..., xn], ...];
//  * else text: one configuration per line, numbers separated by spaces, tabs or commas; empty
//         lines and lines starting with '#' are skipped.
// Every configuration has n finite numbers; at least one. Errors name the file and where (the
// JSON pointer, or the line), one line each:
//   path.txt: line 3: expected 7 numbers, got 6
#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "pcaprm/error.hpp"
#include "pcaprm/io/input_file.hpp"
#include "pcaprm/planner/path_tools.hpp"

namespace pcaprm::apps {

inline constexpr io::input_kind path_input{"path file", 64 * io::mebibyte};

namespace path_file_detail {

[[noreturn]] inline void fail(const std::string& file, const std::string& where,
                              const std::string& what) {
    throw error(errc::invalid_parameter, file + ": " + where + ": " + what);
}

inline Eigen::VectorXd from_json(const nlohmann::json& a, std::size_t n, const std::string& file,
                                 const std::string& where) {
    if (!a.is_array()) fail(file, where, "must be an array of " + std::to_string(n) + " numbers");
    if (a.size() != n)
        fail(file, where,
             "expected " + std::to_string(n) + " numbers, got " + std::to_string(a.size()));
    Eigen::VectorXd q(static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k) {
        if (!a[k].is_number()) fail(file, where + "/" + std::to_string(k), "must be a number");
        const double x = a[k].get<double>();
        if (!std::isfinite(x)) fail(file, where + "/" + std::to_string(k), "must be finite");
        q[static_cast<Eigen::Index>(k)] = x;
    }
    return q;
}

} // namespace path_file_detail

// The configurations of a path file (see the top); n: the robot's coordinate count; key: the
// waypoint field of pcaprm's own path files.
[[nodiscard]] inline std::vector<Eigen::VectorXd>
read_path_file(const std::filesystem::path& path, std::size_t n, std::string_view key) {
    using path_file_detail::fail;
    const std::string file = path.string();
    const std::string text = io::read_input_file(path, path_input);
    std::vector<Eigen::VectorXd> out;
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) fail(file, "the file", "has no configuration");
    if (text[first] == '{' || text[first] == '[') {
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(text);
        } catch (const nlohmann::json::parse_error& e) {
            fail(file, "byte " + std::to_string(e.byte), "not valid JSON");
        }
        if (j.is_object()) {
            const auto it = j.find("path");
            if (it == j.end() || !it->is_array()) fail(file, "/path", "must be an array");
            for (std::size_t i = 0; i < it->size(); ++i) {
                const auto& w = (*it)[i];
                const std::string where = "/path/" + std::to_string(i);
                if (!w.is_object() || !w.contains(key))
                    fail(file, where, "must be an object with \"" + std::string(key) + "\"");
                out.push_back(path_file_detail::from_json(w[std::string(key)], n, file,
                                                          where + "/" + std::string(key)));
            }
        } else {
            for (std::size_t i = 0; i < j.size(); ++i)
                out.push_back(path_file_detail::from_json(j[i], n, file, "/" + std::to_string(i)));
        }
    } else {
        std::size_t line_no = 0, pos = 0;
        while (pos <= text.size()) {
            const auto end = text.find('\n', pos);
            const std::string_view line(text.data() + pos,
                                        (end == std::string::npos ? text.size() : end) - pos);
            ++line_no;
            pos = end == std::string::npos ? text.size() + 1 : end + 1;
            const auto b = line.find_first_not_of(" \t\r,");
            if (b == std::string_view::npos || line[b] == '#') continue;
            std::vector<double> v;
            std::size_t k = b;
            const std::string where = "line " + std::to_string(line_no);
            while (k < line.size()) {
                double x = 0.0;
                const auto r = std::from_chars(line.data() + k, line.data() + line.size(), x);
                if (r.ec != std::errc())
                    fail(file, where, "'" + std::string(line.substr(k, 12)) + "' is not a number");
                if (!std::isfinite(x)) fail(file, where, "a number is not finite");
                v.push_back(x);
                k = static_cast<std::size_t>(r.ptr - line.data());
                const auto next = line.find_first_not_of(" \t\r,", k);
                if (next != std::string_view::npos && next == k)
                    fail(file, where, "numbers must be separated by spaces, tabs or commas");
                k = next == std::string_view::npos ? line.size() : next;
            }
            if (v.size() != n)
                fail(file, where,
                     "expected " + std::to_string(n) + " numbers, got " + std::to_string(v.size()));
            out.push_back(
                Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(n)));
        }
    }
    if (out.empty()) fail(file, "the file", "has no configuration");
    return out;
}

// What a --verify run prints: a summary line on stdout, and the JSON object of its last line
// (the verdict: "certified", "collision", "undecided", or with verification=sampled "free at the
// samples"; the detail names the segment, where on it and the bodies).
[[nodiscard]] inline nlohmann::json verify_report(const std::string& file, std::size_t waypoints,
                                                  path_check mode, const path_verification& v) {
    std::printf("%s: %zu waypoints, %s: %s%s%s\n", file.c_str(), waypoints, to_string(mode),
                v.certified ? "certified free" : (v.valid ? "free at the samples" : "not verified"),
                v.detail.empty() ? "" : ": ", v.detail.c_str());
    nlohmann::json j;
    j["verify"] = file;
    j["waypoints"] = waypoints;
    j["verification"] = to_string(mode);
    j["certified"] = v.certified;
    j["verified"] = v.valid;
    j["verdict"] = v.certified ? "certified"
                   : v.valid   ? "free at the samples"
                               : v.detail.substr(0, v.detail.find(' '));
    j["detail"] = v.detail;
    j["checks"] = v.checks;
    j["queries"] = v.queries;
    j["configurations"] = v.configurations;
    return j;
}

} // namespace pcaprm::apps
