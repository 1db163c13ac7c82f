// SPDX-License-Identifier: MIT
#include "ingest/collisions.hpp"

#include "common/error.hpp"
#include "common/text.hpp"
#include "ingest/fcd_reader.hpp"
#include "ingest/source.hpp"

#include <fmt/format.h>
#include <pugixml.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace davn::ingest {

namespace {

std::string slurp(const std::filesystem::path& path, std::string* sha = nullptr) {
    ByteStream in(path, false);
    std::string text;
    std::vector<char> buf(1 << 16);
    for (;;) {
        const auto got = in.read(buf.data(), buf.size());
        if (got == 0) break;
        text.append(buf.data(), got);
    }
    if (in.gzip_truncated())
        throw Error(fmt::format("cannot decompress {}: the gzip stream ends without its end marker "
                                "(the file was cut short)",
                                display_name(path)));
    if (sha) *sha = in.sha256();
    return text;
}

} // namespace

CollisionLog parse_collisions(std::string text, const std::string& name) {
    CollisionLog log;
    log.file_name = name;
    const std::string original = text;  // the parse below overwrites `text`
    if (std::all_of(text.begin(), text.end(), [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }))
        throw Error(fmt::format("cannot read {} as collisions: empty file", name));
    pugi::xml_document doc;
    const auto res = doc.load_buffer_inplace(text.data(), text.size(), pugi::parse_escapes, pugi::encoding_utf8);
    auto at = [&](const char* p) {
        const auto off = (p >= text.data() && p <= text.data() + text.size()) ? static_cast<std::size_t>(p - text.data()) : 0;
        return place_in_text(name, original, off);
    };
    if (!res) {
        // An element left open with nothing but white space after it: cut short.
        if (res.status == pugi::status_end_element_mismatch &&
            original.find_first_not_of(" \t\r\n", static_cast<std::size_t>(res.offset)) == std::string::npos)
            throw Error(fmt::format("truncated collision file: {} ends at {} inside an element", name,
                                    place_in_text(name, original, text.size())));
        throw Error(fmt::format("cannot parse XML at {}: {}", place_in_text(name, original, static_cast<std::size_t>(res.offset)),
                                lower_first(res.description())));
    }
    const auto root = doc.document_element();
    if (!root) throw Error(fmt::format("cannot read {} as collisions: no root element", name));
    if (std::strcmp(root.name(), "collisions") != 0)
        throw Error(fmt::format("cannot read {} as collisions: wrong root element <{}> at {} (expected <collisions>)",
                                name, root.name(), at(root.name() - 1)));
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    for (auto c = root.child("collision"); c; c = c.next_sibling("collision")) {
        Collision row;
        row.where = at(c.name() - 1);
        auto text_attr = [&](const char* attr, bool required) -> std::string {
            const auto a = c.attribute(attr);
            if (!a) {
                if (required)
                    throw Error(fmt::format("cannot find attribute '{}' of the collision at {}", attr, row.where));
                return {};
            }
            return a.value();
        };
        auto num_attr = [&](const char* attr, bool required) -> double {
            const auto a = c.attribute(attr);
            if (!a) {
                if (required)
                    throw Error(fmt::format("cannot find attribute '{}' of the collision at {}", attr, row.where));
                return nan;
            }
            const char* v = a.value();
            const char* e = v + std::strlen(v);
            double d = 0.0;
            const auto [p, ec] = std::from_chars(v, e, d);
            if (ec != std::errc() || p != e || v == e || !std::isfinite(d))
                throw Error(fmt::format("cannot parse attribute '{}' of collision at {}: '{}' is not a finite number",
                                        attr, at(v), v));
            return d;
        };
        row.time = num_attr("time", true);
        row.collider = text_attr("collider", true);
        row.victim = text_attr("victim", true);
        row.type = text_attr("type", false);
        row.lane = text_attr("lane", false);
        row.pos = num_attr("pos", false);
        row.collider_speed = num_attr("colliderSpeed", false);
        row.victim_speed = num_attr("victimSpeed", false);
        log.rows.push_back(std::move(row));
    }
    return log;
}

CollisionLog read_collisions(const std::filesystem::path& path) {
    std::string sha;
    auto text = slurp(path, &sha);
    auto log = parse_collisions(std::move(text), display_name(path));
    log.sha256 = sha;
    return log;
}

std::vector<std::string> emergency_types(const std::vector<std::filesystem::path>& files) {
    std::vector<std::string> out;
    for (const auto& f : files) {
        auto text = slurp(f);
        const std::string original = text;  // the parse overwrites `text`
        pugi::xml_document doc;
        const auto res = doc.load_buffer_inplace(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
        if (!res)
            throw Error(fmt::format("cannot parse XML at {}: {}",
                                    place_in_text(display_name(f), original, static_cast<std::uint64_t>(res.offset)),
                                    lower_first(res.description())));
        for (const auto& x : doc.select_nodes("//vType[@vClass='emergency']")) {
            std::string id = x.node().attribute("id").value();
            if (!id.empty() && std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
        }
    }
    return out;
}

CollisionColumns join_collisions(const CollisionLog& log, const FcdReader& fcd) {
    const auto& times = fcd.step_times();
    CollisionColumns c;
    double previous = -std::numeric_limits<double>::infinity();
    for (const auto& row : log.rows) {
        // SUMO logs collisions in time order; the layout relies on it.
        if (row.time < previous) {
            throw Error(fmt::format("cannot use the collision at {}: its time {} is before the previous "
                                    "collision's {}",
                                    row.where, row.time, previous));
        }
        previous = row.time;
        const auto ci = fcd.find_vehicle(row.collider);
        const auto vi = fcd.find_vehicle(row.victim);
        if (ci < 0 || vi < 0) {
            const bool col = ci < 0;
            throw Error(fmt::format("cannot resolve {} '{}' of the collision at {}: {} never lists that vehicle",
                                    col ? "collider" : "victim", col ? row.collider : row.victim, row.where,
                                    fcd.summary().file_name));
        }
        // The step of that time; times are printed with the same digits in both files.
        const auto it = std::lower_bound(times.begin(), times.end(), row.time - 1e-9);
        const bool hit = it != times.end() && std::abs(*it - row.time) <= 1e-9;
        c.time.push_back(row.time);
        c.step.push_back(hit ? static_cast<std::int32_t>(it - times.begin()) : -1);
        c.collider.push_back(ci);
        c.victim.push_back(vi);
        c.type.push_back(row.type);
        c.lane.push_back(row.lane);
        c.pos.push_back(row.pos);
        c.collider_speed.push_back(row.collider_speed);
        c.victim_speed.push_back(row.victim_speed);
    }
    return c;
}

} // namespace davn::ingest
