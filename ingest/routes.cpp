// SPDX-License-Identifier: MIT
#include "ingest/routes.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/text.hpp"
#include "ingest/source.hpp"

#include <fmt/format.h>
#include <pugixml.hpp>

#include <cstring>
#include <sstream>

namespace davn::ingest {

namespace {

pugi::xml_document parse(const std::filesystem::path& file, const std::string& text) {
    pugi::xml_document doc;
    const auto res = doc.load_buffer(text.data(), text.size(), pugi::parse_default | pugi::parse_comments,
                                     pugi::encoding_utf8);
    if (!res) {
        throw Error(fmt::format("cannot parse XML at {}: {}", place_in_text(display_name(file), text, res.offset),
                                lower_first(res.description())));
    }
    return doc;
}

} // namespace

std::optional<std::string> unknown_route_edge(const std::filesystem::path& file, const std::set<std::string>& edges) {
    const auto text = read_file(file);
    const auto doc = parse(file, text);
    for (const auto& x : doc.select_nodes("//*[@edges or @from or @to or @via]")) {
        const auto node = x.node();
        for (const char* key : {"edges", "from", "to", "via"}) {
            std::istringstream words(node.attribute(key).value());
            std::string edge;
            while (words >> edge) {
                if (edges.contains(edge)) continue;
                auto owner = node;
                while (owner && !owner.attribute("id")) owner = owner.parent();
                return fmt::format("{}: {} '{}' names edge '{}', which the network does not have",
                                   place_in_text(file.string(), text, static_cast<std::uint64_t>(node.offset_debug())),
                                   owner ? owner.name() : node.name(), owner ? owner.attribute("id").value() : "",
                                   edge);
            }
        }
    }
    return std::nullopt;
}

std::size_t set_vehicle_types(const std::filesystem::path& in, const std::filesystem::path& out,
                              const std::function<std::vector<std::string>(std::size_t n)>& types) {
    const auto text = read_file(in);
    auto doc = parse(in, text);
    const auto root = doc.child("routes");
    if (!root) throw Error(fmt::format("'{}' is not a SUMO routes file (no <routes>)", display_name(in)));
    std::vector<pugi::xml_node> vehicles;
    for (auto n : root.children())
        if (std::strcmp(n.name(), "trip") == 0 || std::strcmp(n.name(), "vehicle") == 0) vehicles.push_back(n);
    const auto chosen = types(vehicles.size());
    if (chosen.size() != vehicles.size())
        throw Error(fmt::format("{} types for the {} vehicles of '{}'", chosen.size(), vehicles.size(),
                                display_name(in)));
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
        auto a = vehicles[i].attribute("type");
        if (!a) a = vehicles[i].insert_attribute_after("type", vehicles[i].attribute("id"));
        a.set_value(chosen[i].c_str());
    }
    std::ostringstream s;
    doc.save(s, "    ", pugi::format_default, pugi::encoding_utf8);
    write_file(out, s.str());
    return vehicles.size();
}

} // namespace davn::ingest
