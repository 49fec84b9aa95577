#pragma once
// The .json files of a folder, sorted: the scene files the on-demand tools read (certify_edges,
// sphere_tier_diff).
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace pcaprm_tools {

[[nodiscard]] inline std::vector<std::filesystem::path> json_files(const std::string& folder) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(folder))
        if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

} // namespace pcaprm_tools
