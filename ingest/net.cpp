// SPDX-License-Identifier: MIT
#include "ingest/net.hpp"

#include "common/error.hpp"
#include "common/text.hpp"
#include "ingest/source.hpp"

#include <fmt/format.h>
#include <pugixml.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <string_view>

namespace davn::ingest {

namespace {

// The uncompressed XML of a .net.xml or .net.xml.gz.
std::string read_xml(const std::filesystem::path& net) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(net, ec))
        throw Error(fmt::format("cannot read network '{}': no such file", net.string()));
    ByteStream in(net, false);
    std::string text;
    char buf[1 << 16];
    while (const auto n = in.read(buf, sizeof buf)) text.append(buf, n);
    if (in.gzip_truncated()) throw Error(fmt::format("cannot read network '{}': its gzip data ends early", net.string()));
    return text;
}

// One number of an attribute's value: the whole of `s`, finite.
std::optional<double> number(std::string_view s) {
    double v = 0.0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

// The parsed document and where its bytes were, for messages.
class Net {
public:
    explicit Net(const std::filesystem::path& net) : m_name(display_name(net)), m_text(read_xml(net)), m_original(m_text) {
        // The parse overwrites m_text in place; m_original keeps the bytes.
        const auto res = m_doc.load_buffer_inplace(m_text.data(), m_text.size(), pugi::parse_default, pugi::encoding_utf8);
        if (!res) {
            throw Error(fmt::format("cannot parse XML at {}: {}", place(static_cast<std::size_t>(res.offset)),
                                    lower_first(res.description())));
        }
    }

    const pugi::xml_document& doc() const { return m_doc; }

    std::string place(std::size_t offset) const { return place_in_text(m_name, m_original, offset); }
    // The place of an element's '<'.
    std::string place(const pugi::xml_node& n) const { return place(offset_of(n.name()) - 1); }
    // The place of byte `at` of an attribute's value (its element's when
    // the value is not in the buffer, as an absent one is not).
    std::string place(const pugi::xml_node& n, const pugi::xml_attribute& a, std::size_t at = 0) const {
        const char* v = a.value();
        if (v < m_text.data() || v >= m_text.data() + m_text.size()) return place(n);
        return place(offset_of(v) + at);
    }

private:
    std::size_t offset_of(const char* p) const { return static_cast<std::size_t>(p - m_text.data()); }

    std::string m_name;
    std::string m_text, m_original;
    pugi::xml_document m_doc;
};

RoadLane read_lane(const Net& net, const pugi::xml_node& lane, const std::string& edge) {
    RoadLane l;
    l.id = lane.attribute("id").value();
    l.edge = edge;
    if (l.id.empty()) throw Error(fmt::format("cannot read a lane of edge '{}' at {}: it has no id", edge, net.place(lane)));
    const auto error = [&](const pugi::xml_attribute& a, std::size_t at, const std::string& what) {
        return Error(fmt::format("cannot read lane '{}' at {}: {}", l.id, net.place(lane, a, at), what));
    };
    const auto length = lane.attribute("length");
    const auto len = number(length.value());
    if (!len || !(*len > 0.0)) throw error(length, 0, fmt::format("its length '{}' is not a positive number", length.value()));
    l.length_m = *len;
    const auto index = lane.attribute("index");
    const std::string_view iv = index.value();
    const auto [p, ec] = std::from_chars(iv.data(), iv.data() + iv.size(), l.index);
    if (iv.empty() || ec != std::errc() || p != iv.data() + iv.size() || l.index < 0)
        throw error(index, 0, fmt::format("its index '{}' is not a whole number from 0", iv));
    const auto shape = lane.attribute("shape");
    if (shape.empty()) throw error(shape, 0, "it has no shape");
    const std::string_view s = shape.value();
    // "x,y x,y ..." (or "x,y,z ..."): points apart by whitespace.
    for (std::size_t at = s.find_first_not_of(" \t\r\n"); at != std::string_view::npos;
         at = s.find_first_not_of(" \t\r\n", at)) {
        const auto end = std::min(s.find_first_of(" \t\r\n", at), s.size());
        const auto point = s.substr(at, end - at);
        const auto c1 = point.find(',');
        const auto c2 = c1 == std::string_view::npos ? c1 : point.find(',', c1 + 1);
        const auto x = number(point.substr(0, c1));
        const auto y = c1 == std::string_view::npos ? std::nullopt : number(point.substr(c1 + 1, c2 - c1 - 1));
        const bool z_ok = c2 == std::string_view::npos || number(point.substr(c2 + 1)).has_value();
        if (!x || !y || !z_ok)
            throw error(shape, at, fmt::format("its shape has '{}' where a point x,y or x,y,z belongs", point));
        l.x_m.push_back(*x);
        l.y_m.push_back(*y);
        at = end;
    }
    if (l.x_m.size() < 2)
        throw error(shape, 0, fmt::format("its shape '{}' has {} point{}; a lane has at least 2", s, l.x_m.size(),
                                   l.x_m.size() == 1 ? "" : "s"));
    return l;
}

Area read_location(const Net& net, const pugi::xml_node& location) {
    const auto b = location.attribute("convBoundary");
    if (b.empty()) throw Error(fmt::format("cannot read the location at {}: it has no convBoundary", net.place(location)));
    const std::string_view s = b.value();
    const auto error = [&](std::size_t at, const char* what) {
        return Error(fmt::format("cannot read the location at {}: its convBoundary '{}' {}", net.place(location, b, at),
                                 s, what));
    };
    if (std::count(s.begin(), s.end(), ',') != 3) throw error(0, "is not four numbers xmin,ymin,xmax,ymax");
    double v[4] = {};
    std::size_t at = 0;
    for (auto& x : v) {
        const auto end = std::min(s.find(',', at), s.size());
        const auto n = number(s.substr(at, end - at));
        if (!n) throw error(at, "is not four numbers xmin,ymin,xmax,ymax");
        x = *n;
        at = end + 1;
    }
    if (v[0] > v[2] || v[1] > v[3]) throw error(0, "has a minimum above its maximum");
    return {v[0], v[1], v[2], v[3]};
}

} // namespace

davn::Road read_net_road(const std::filesystem::path& path) {
    const Net net(path);
    const auto root = net.doc().document_element();
    if (std::strcmp(root.name(), "net") != 0) {
        throw Error(fmt::format("cannot read network at {}: its root element is <{}>, not a SUMO network's <net>",
                                net.place(root), root.name()));
    }
    davn::Road road;
    road.area_source = davn::Road::AreaSource::network;
    bool located = false;
    for (const auto& child : root.children()) {
        if (std::strcmp(child.name(), "location") == 0 && !located) {
            road.area = read_location(net, child);
            located = true;
        } else if (std::strcmp(child.name(), "edge") == 0) {
            if (std::strcmp(child.attribute("function").value(), "internal") == 0) continue;
            const std::string edge = child.attribute("id").value();
            if (edge.empty()) throw Error(fmt::format("cannot read an edge at {}: it has no id", net.place(child)));
            for (const auto& lane : child.children("lane")) road.lanes.push_back(read_lane(net, lane, edge));
        }
    }
    if (!located) {
        throw Error(fmt::format("cannot read network at {}: it has no <location> with its convBoundary (the area)",
                                net.place(root)));
    }
    return road;
}

} // namespace davn::ingest
