// SPDX-License-Identifier: MIT
#include "ingest/net.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/text.hpp"
#include "ingest/source.hpp"

#include <fmt/format.h>
#include <pugixml.hpp>

#include <charconv>
#include <cmath>
#include <cstring>

namespace davn::ingest {

std::vector<NetLane> read_net_lanes(const std::filesystem::path& net) {
    auto text = read_file(net);
    const std::string original = text;  // the parse overwrites `text`
    const auto name = display_name(net);
    pugi::xml_document doc;
    const auto res = doc.load_buffer_inplace(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!res) {
        throw Error(fmt::format("cannot parse XML at {}: {}", place_in_text(name, original, res.offset),
                                lower_first(res.description())));
    }
    std::vector<NetLane> lanes;
    for (const auto& x : doc.select_nodes("/net/edge/lane")) {
        const auto lane = x.node();
        const auto at = [&] {
            return place_in_text(name, original, static_cast<std::size_t>(lane.name() - 1 - text.data()));
        };
        NetLane l;
        l.id = lane.attribute("id").value();
        const char* v = lane.attribute("length").value();
        const char* e = v + std::strlen(v);
        const auto [p, ec] = std::from_chars(v, e, l.length_m);
        if (l.id.empty() || ec != std::errc() || p != e || !(l.length_m > 0.0) || !std::isfinite(l.length_m)) {
            throw Error(fmt::format("cannot read lane '{}' at {}: its length '{}' is not a positive number", l.id,
                                    at(), v));
        }
        lanes.push_back(std::move(l));
    }
    return lanes;
}

} // namespace davn::ingest
