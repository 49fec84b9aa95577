#pragma once
// tinyxml2 helpers shared by the URDF and SRDF readers (pcaprm::urdf component): loading a file
// with the line of an XML error, naming an element as the user wrote it, reading numbers.
// Every message has the form  FILE[:LINE]: <element name="...">: problem.
#include <tinyxml2.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "../error.hpp"
#include "../io/input_file.hpp"

namespace pcaprm::robots::urdf_detail {

[[noreturn]] inline void fail(const std::string& what) {
    throw error(errc::invalid_parameter, what);
}

// "FILE:LINE" (or "FILE" when the line is unknown).
[[nodiscard]] inline std::string where(const std::string& file, int line) {
    return line > 0 ? file + ":" + std::to_string(line) : file;
}

// <tag name="value"> (or <tag> when it has no name attribute).
[[nodiscard]] inline std::string element_name(const tinyxml2::XMLElement* e) {
    // Appended piece by piece: GCC 12 reports a -Wrestrict false positive for "<" + std::string.
    std::string s = "<";
    s += e->Name();
    if (const char* n = e->Attribute("name")) {
        s += " name=\"";
        s += n;
        s += '"';
    }
    s += '>';
    return s;
}

[[nodiscard]] inline std::string where(const std::string& file, const tinyxml2::XMLElement* e) {
    return where(file, e->GetLineNum()) + ": " + element_name(e);
}

[[nodiscard]] inline std::string attribute(const tinyxml2::XMLElement* e, const char* name) {
    const char* a = e->Attribute(name);
    return a ? std::string(a) : std::string();
}

// A required, non-empty attribute.
[[nodiscard]] inline std::string
required_attribute(const std::string& file, const tinyxml2::XMLElement* e, const char* name) {
    const char* a = e->Attribute(name);
    if (!a || !*a) fail(where(file, e) + ": missing attribute '" + name + "'");
    return a;
}

// Whitespace-separated numbers; false on anything that is not a number (inf and nan parse, the
// caller decides whether they are allowed).
[[nodiscard]] inline bool parse_numbers(const std::string& text, std::vector<double>& out) {
    out.clear();
    std::istringstream in(text);
    std::string token;
    while (in >> token) {
        char* end = nullptr;
        const double v = std::strtod(token.c_str(), &end);
        if (end == token.c_str() || *end != '\0') return false;
        out.push_back(v);
    }
    return true;
}

// The file as a tinyxml2 document: a missing, non-regular or too large file (errc::io_error),
// malformed XML with its line.
// `kind` is "URDF" or "SRDF".
[[nodiscard]] inline std::unique_ptr<tinyxml2::XMLDocument>
load_xml(const std::filesystem::path& path, const char* kind) {
    const std::string file = path.string();
    // A regular file of at most 16 MB; a FIFO, a device or a directory is refused by name,
    // unopened (io/input_file.hpp).
    const std::string text = io::read_input_file(
        path, std::string_view(kind) == "SRDF" ? io::srdf_input : io::urdf_input);
    auto doc = std::make_unique<tinyxml2::XMLDocument>();
    if (doc->Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
        fail(where(file, doc->ErrorLineNum()) + ": malformed XML (" + doc->ErrorName() + ")");
    const tinyxml2::XMLElement* root = doc->RootElement();
    if (!root) fail(file + ": malformed XML (no root element)");
    if (std::string(root->Name()) != "robot")
        fail(where(file, root) + ": the root element of a " + kind + " must be <robot>");
    return doc;
}

[[nodiscard]] inline std::string quoted_list(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names)
        s += (s.empty() ? "'" : ", '") + n + "'";
    return s;
}

} // namespace pcaprm::robots::urdf_detail
