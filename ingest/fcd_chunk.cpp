// SPDX-License-Identifier: MIT
#include "ingest/fcd_chunk.hpp"

#include "common/error.hpp"
#include "common/text.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

namespace davn::ingest::detail {

namespace {

// NUL-terminated `s` equals the literal.
template <std::size_t N> bool is(const char* s, const char (&lit)[N]) {
    for (std::size_t i = 0; i < N; ++i)
        if (s[i] != lit[i]) return false;
    return true;
}

// Exact fast path for the plain decimals SUMO prints ("-12.34"): with at
// most 15 significant digits the mantissa and 10^k are exact doubles, and
// one IEEE division rounds correctly, so the result equals std::from_chars.
// Anything else (exponents, more digits, junk) returns false.
bool fast_decimal(const char* s, double& out) {
    static constexpr double pow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                       1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const bool neg = *s == '-';
    if (neg) ++s;
    std::uint64_t m = 0;
    int digits = 0, frac = 0;
    const char* d0 = s;
    while (static_cast<unsigned>(*s - '0') < 10u) {
        m = m * 10 + static_cast<unsigned>(*s - '0');
        ++s;
        ++digits;
    }
    if (s == d0) return false;
    if (*s == '.') {
        ++s;
        const char* f0 = s;
        while (static_cast<unsigned>(*s - '0') < 10u) {
            m = m * 10 + static_cast<unsigned>(*s - '0');
            ++s;
            ++digits;
            ++frac;
        }
        if (s == f0) return false;
    }
    if (*s != '\0' || digits > 15) return false;
    double v = static_cast<double>(m);
    if (frac) v /= pow10[frac];
    out = neg ? -v : v;
    return true;
}

// Digits after the decimal point of a plain decimal; -1 with an exponent.
int decimals(const char* s) {
    const char* dot = std::strchr(s, '.');
    if (std::strpbrk(s, "eE")) return -1;
    return dot ? static_cast<int>(std::strlen(dot + 1)) : 0;
}

double pow10_int(int d) {
    double p = 1.0;
    for (int i = 0; i < d; ++i) p *= 10.0;
    return p;
}

} // namespace

double step_difference(double t, const std::string& text, double previous, const std::string& previous_text) {
    const int d = std::max(decimals(text.c_str()), decimals(previous_text.c_str()));
    double diff = t - previous;
    if (d >= 0 && d <= 9) diff = std::round(diff * pow10_int(d)) / pow10_int(d);
    return diff;
}

void note_ignored(std::vector<std::string>& list, std::string_view what) {
    for (const auto& s : list)
        if (s == what) return;
    list.emplace_back(what);
}

void Chunk::parse() {
    vehicles.clear();
    lanes.clear();
    types.clear();
    seen_in_step.clear();
    lane_cache.clear();
    leader_cache.clear();
    prev_order.clear();
    diffs.clear();
    ignored_attributes.clear();
    ignored_elements.clear();
    batch.clear();
    steps = 0;
    present_seen = 0;
    error = nullptr;
    at_boundary = false;
    try {
        parse_all();
    } catch (...) {
        error = std::current_exception();
        error_after_boundary = at_boundary;
    }
}

std::uint64_t Chunk::offset_of(const char* p) const {
    if (p >= data && p <= data + size) return offset + static_cast<std::uint64_t>(p - data);
    return offset;
}

double Chunk::number(const char* value, const char* attr, pugi::xml_node v, const char* id) {
    double fast = 0.0;
    if (fast_decimal(value, fast)) return fast;
    const char* end = value + std::strlen(value);
    double d = 0.0;
    const auto [ptr, ec] = std::from_chars(value, end, d);
    if (ec != std::errc() || ptr != end || !std::isfinite(d) || value == end) {
        const char* what = (ec == std::errc() && ptr == end && value != end) ? "not a finite number"
                                                                             : "not a number";
        if (id)
            throw Error(fmt::format("cannot parse attribute '{}' of {} '{}' at {}: '{}' is {}", attr, v.name(),
                                    id, where_ptr(value), value, what));
        throw Error(fmt::format("cannot parse attribute '{}' of {} at {}: '{}' is {}", attr, v.name(),
                                where_ptr(value), value, what));
    }
    return d;
}

void Chunk::parse_all() {
    if (size == 0) return;
    // Entity decoding costs time on every value; most FCD has no '&' at all.
    const bool escapes = std::memchr(data, '&', size) != nullptr;
    const auto res = doc.load_buffer_inplace(data, size,
                                             escapes ? parse_flags : parse_flags & ~pugi::parse_escapes,
                                             pugi::encoding_utf8);
    if (!res)
        throw Error(fmt::format("cannot parse XML at {}: {}",
                                namer.where(offset + static_cast<std::uint64_t>(res.offset)),
                                lower_first(res.description())));
    for (pugi::xml_node ts = doc.first_child(); ts; ts = ts.next_sibling()) {
        if (ts.type() != pugi::node_element) continue;
        if (std::strcmp(ts.name(), "timestep") != 0) {
            note_ignored(ignored_elements, ts.name());
            continue;
        }
        timestep(ts);
    }
}

void Chunk::timestep(pugi::xml_node ts) {
    const char* time_text = nullptr;
    for (pugi::xml_attribute a = ts.first_attribute(); a; a = a.next_attribute()) {
        if (std::strcmp(a.name(), "time") == 0)
            time_text = a.value();
        else
            note_ignored(ignored_attributes, std::string("timestep/") + a.name());
    }
    if (!time_text)
        throw Error(fmt::format("cannot find attribute 'time' of the timestep at {}", where_node(ts)));
    const double t = number(time_text, "time", ts, nullptr);
    if (steps == 0) {
        // The first step's order against the previous chunk is checked
        // when the chunks are merged, here in the file.
        first_time = t;
        first_time_text = time_text;
        first_step_offset = offset_of(ts.name() - 1);
        at_boundary = true;
    } else {
        if (!(t > last_time))
            throw Error(fmt::format("cannot accept the timestep t={} at {}: time does not increase (previous "
                                    "timestep t={})",
                                    time_text, where_node(ts), last_time_text));
        diffs.push_back(step_difference(t, std::string(time_text), last_time, last_time_text));
    }
    last_time = t;
    last_time_text = time_text;
    const std::uint64_t step_no = ++steps;  // 1-based mark for seen_in_step

    const std::size_t first = batch.records();
    step_first = first;
    order.clear();
    pending.clear();
    for (pugi::xml_node v = ts.first_child(); v; v = v.next_sibling()) {
        if (v.type() != pugi::node_element) continue;
        if (std::strcmp(v.name(), "vehicle") != 0) {
            note_ignored(ignored_elements, std::string("timestep/") + v.name());
            continue;
        }
        record(v, step_no);
    }
    // Leaders named before their own record in this step.
    for (const auto& p : pending) {
        bool added = false;
        const auto li = vehicles.intern(p.id, added);
        if (added) add_vehicle_slot("");
        batch.leader[p.record] = li;
    }
    const auto n = batch.records() - first;
    order.resize(n);
    std::swap(order, prev_order);
    batch.time.push_back(t);
    batch.count.push_back(static_cast<std::uint32_t>(n));
}

void Chunk::add_vehicle_slot(std::string_view type) {
    types.emplace_back(type);
    seen_in_step.push_back(0);
    lane_cache.push_back(-1);
    leader_cache.push_back(-1);
}

void Chunk::record(pugi::xml_node v, std::uint64_t step_no) {
    const char *id = nullptr, *type = nullptr, *lane = nullptr, *leader = nullptr;
    const char *x = nullptr, *y = nullptr, *speed = nullptr, *angle = nullptr, *pos = nullptr;
    const char *accel = nullptr, *lgap = nullptr, *lspeed = nullptr;
    for (pugi::xml_attribute a = v.first_attribute(); a; a = a.next_attribute()) {
        const char* an = a.name();
        const char* val = a.value();
        switch (an[0]) {
        case 'x':
            if (an[1] == 0) { x = val; continue; }
            break;
        case 'y':
            if (an[1] == 0) { y = val; continue; }
            break;
        case 'i':
            if (is(an, "id")) { id = val; continue; }
            break;
        case 'p':
            if (is(an, "pos")) { pos = val; continue; }
            break;
        case 't':
            if (is(an, "type")) { type = val; continue; }
            break;
        case 's':
            if (is(an, "speed")) { speed = val; continue; }
            break;
        case 'a':
            if (is(an, "angle")) { angle = val; continue; }
            if (is(an, "acceleration")) { accel = val; continue; }
            break;
        case 'l':
            if (is(an, "lane")) { lane = val; continue; }
            if (is(an, "leaderID")) { leader = val; continue; }
            if (is(an, "leaderGap")) { lgap = val; continue; }
            if (is(an, "leaderSpeed")) { lspeed = val; continue; }
            break;
        default:
            break;
        }
        note_ignored(ignored_attributes, an);
    }
    if (!id)
        throw Error(fmt::format("cannot find attribute 'id' of the vehicle at {}", where_node(v)));
    for (const auto& [value, attr] : {std::pair{x, "x"}, std::pair{y, "y"}, std::pair{speed, "speed"}})
        if (!value)
            throw Error(fmt::format("cannot find attribute '{}' of vehicle '{}' at {}", attr, id, where_node(v)));

    // Steps list mostly the same vehicles in the same order: try the
    // vehicle at this position of the previous step before hashing.
    const std::size_t k = batch.records() - step_first;
    bool added = false;
    std::int32_t vi = -1;
    if (k < prev_order.size() && vehicles.names()[prev_order[k]] == id) vi = prev_order[k];
    else vi = vehicles.intern(id, added);
    if (k < order.size()) order[k] = vi;
    else order.push_back(vi);
    std::string_view base;
    if (type) {
        base = type;
        base = base.substr(0, base.find('@'));  // bluelight renames: car@veh.12
    }
    if (added) add_vehicle_slot(base);
    else if (types[vi].empty() && !base.empty()) types[vi] = base;
    if (seen_in_step[vi] == step_no)
        throw Error(fmt::format("cannot accept vehicle '{}' at {}: it appears twice in the timestep t={}", id,
                                where_node(v), last_time_text));
    seen_in_step[vi] = step_no;

    unsigned present = 0;
    batch.vehicle.push_back(vi);
    batch.x.push_back(number(x, "x", v, id));
    batch.y.push_back(number(y, "y", v, id));
    batch.speed.push_back(number(speed, "speed", v, id));
    if (angle) present |= attr_angle;
    batch.angle.push_back(angle ? number(angle, "angle", v, id) : nan);
    if (pos) present |= attr_pos;
    batch.pos.push_back(pos ? number(pos, "pos", v, id) : nan);
    if (accel) present |= attr_acceleration;
    batch.acceleration.push_back(accel ? number(accel, "acceleration", v, id) : nan);
    if (type) present |= attr_type;

    std::int32_t li = -1;
    if (lane) {
        present |= attr_lane;
        const auto c = lane_cache[vi];
        if (c >= 0 && lanes.names()[c] == lane) {
            li = c;
        } else {
            bool lane_added = false;
            li = lanes.intern(lane, lane_added);
            lane_cache[vi] = li;
        }
    }
    batch.lane.push_back(li);

    std::int32_t ldr = -1;
    double gap = nan, lsp = nan;
    if (leader || lgap || lspeed) present |= attr_leader;
    if (leader && *leader) {
        const auto c = leader_cache[vi];
        if (c >= 0 && vehicles.names()[c] == leader) {
            ldr = c;
        } else {
            ldr = vehicles.find(leader);
            if (ldr < 0) pending.push_back({batch.records() - 1, leader});
            else leader_cache[vi] = ldr;
        }
        if (lgap) gap = number(lgap, "leaderGap", v, id);
        if (lspeed) lsp = number(lspeed, "leaderSpeed", v, id);
    } else if (!leader) {
        // Without leaderID the numbers stand for themselves, except SUMO's
        // "no leader" pair -1, -1, which is never stored.
        if (lgap) gap = number(lgap, "leaderGap", v, id);
        if (lspeed) lsp = number(lspeed, "leaderSpeed", v, id);
        if (gap == -1.0 && lsp == -1.0) gap = lsp = nan;
    } else {
        // leaderID="": no leader; SUMO's -1 placeholders must still be numbers.
        if (lgap) number(lgap, "leaderGap", v, id);
        if (lspeed) number(lspeed, "leaderSpeed", v, id);
    }
    batch.leader.push_back(ldr);
    batch.leader_gap.push_back(gap);
    batch.leader_speed.push_back(lsp);
    present_seen |= present;
}

} // namespace davn::ingest::detail
