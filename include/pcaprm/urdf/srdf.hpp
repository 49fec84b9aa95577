#pragma once
// SRDF (MoveIt's Semantic Robot Description Format) as data, read with tinyxml2: the planning
// groups, the disabled collision pairs and the named states. What the names refer to is checked
// against the URDF by load_urdf_robot (urdf_robot.hpp), which knows the model; this reader checks
// the XML and the attributes only.
//
//   <group name="arm"> with <chain base_link tip_link>, <joint name>, <link name>, <group name>
//                         (a nested group), <passive_joint name> (read, never planned)
//   <group_state group name> with <joint name value>
//   <disable_collisions link1 link2 reason>
// Other elements (virtual_joint, end_effector, ...) are ignored.
#include <tinyxml2.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "xml_detail.hpp"

namespace pcaprm::robots {

// A name as written in the SRDF, with its line (for messages).
struct srdf_name {
    std::string name;
    int line = 0;
};

struct srdf_chain {
    std::string base_link, tip_link;
    int line = 0;
};

struct srdf_group {
    std::string name;
    int line = 0;
    std::vector<srdf_chain> chains;
    std::vector<srdf_name> joints, links, subgroups, passive_joints;
};

struct srdf_group_state {
    std::string group, name;
    int line = 0;
    std::vector<std::pair<srdf_name, double>> values; // joint, value
};

struct srdf_disabled_pair {
    std::string link1, link2, reason;
    int line = 0;
};

struct srdf_model {
    std::string file; // as given, for messages
    std::vector<srdf_group> groups;
    std::vector<srdf_group_state> states;
    std::vector<srdf_disabled_pair> disabled;

    [[nodiscard]] const srdf_group* find_group(std::string_view name) const {
        for (const auto& g : groups)
            if (g.name == name) return &g;
        return nullptr;
    }
    [[nodiscard]] std::vector<std::string> group_names() const {
        std::vector<std::string> n;
        for (const auto& g : groups)
            n.push_back(g.name);
        return n;
    }
};

[[nodiscard]] inline srdf_model read_srdf(const std::filesystem::path& path) {
    using namespace urdf_detail;
    const auto doc = load_xml(path, "SRDF");
    srdf_model m;
    m.file = path.string();
    const std::string& f = m.file;
    const tinyxml2::XMLElement* root = doc->RootElement();
    for (const auto* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string tag = e->Name();
        if (tag == "group") {
            srdf_group g;
            g.name = required_attribute(f, e, "name");
            g.line = e->GetLineNum();
            if (m.find_group(g.name)) fail(where(f, e) + ": a second group of this name");
            for (const auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
                const std::string ct = c->Name();
                if (ct == "chain") {
                    g.chains.push_back({required_attribute(f, c, "base_link"),
                                        required_attribute(f, c, "tip_link"), c->GetLineNum()});
                } else if (ct == "joint" || ct == "link" || ct == "group" ||
                           ct == "passive_joint") {
                    srdf_name n{required_attribute(f, c, "name"), c->GetLineNum()};
                    (ct == "joint"           ? g.joints
                     : ct == "link"          ? g.links
                     : ct == "passive_joint" ? g.passive_joints
                                             : g.subgroups)
                        .push_back(std::move(n));
                }
            }
            m.groups.push_back(std::move(g));
        } else if (tag == "group_state") {
            srdf_group_state s;
            s.group = required_attribute(f, e, "group");
            s.name = required_attribute(f, e, "name");
            s.line = e->GetLineNum();
            for (const auto* c = e->FirstChildElement("joint"); c;
                 c = c->NextSiblingElement("joint")) {
                srdf_name n{required_attribute(f, c, "name"), c->GetLineNum()};
                const std::string text = required_attribute(f, c, "value");
                std::vector<double> v;
                if (!parse_numbers(text, v) || v.size() != 1 || !std::isfinite(v[0]))
                    fail(where(f, c) + ": value '" + text + "' is not a finite number");
                s.values.emplace_back(std::move(n), v[0]);
            }
            m.states.push_back(std::move(s));
        } else if (tag == "disable_collisions") {
            m.disabled.push_back({required_attribute(f, e, "link1"),
                                  required_attribute(f, e, "link2"), attribute(e, "reason"),
                                  e->GetLineNum()});
        }
    }
    return m;
}

} // namespace pcaprm::robots
