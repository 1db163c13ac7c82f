// SPDX-License-Identifier: MIT
#include "ingest/trips.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/text.hpp"
#include "ingest/source.hpp"

#include <fmt/format.h>
#include <pugixml.hpp>

#include <cstring>
#include <sstream>

namespace davn::ingest {

std::size_t set_vehicle_types(const std::filesystem::path& in, const std::filesystem::path& out,
                              const std::function<std::vector<std::string>(std::size_t n)>& types) {
    const auto text = read_file(in);
    pugi::xml_document doc;
    const auto res = doc.load_buffer(text.data(), text.size(), pugi::parse_default | pugi::parse_comments,
                                     pugi::encoding_utf8);
    if (!res) {
        throw Error(fmt::format("cannot parse XML at {}: {}", place_in_text(display_name(in), text, res.offset),
                                lower_first(res.description())));
    }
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
