// SPDX-License-Identifier: MIT
#include "ingest/fcd_chunk.hpp"

#include "common/error.hpp"
#include "common/text.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

namespace davn::ingest::detail {

namespace {

// The scan's fallback: the chunk is parsed again by pugixml's DOM.
struct Refused {};

// XML name characters as pugixml classes them, ASCII only: the scan leaves
// any other byte to the DOM.
constexpr bool is_name_start(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':';
}
constexpr bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }

const char* skip_space(const char* p, const char* e) {
    while (p < e && is_space(*p)) ++p;
    return p;
}

// [p, e) starts with `tag` followed by what may end an element's name.
template <std::size_t N> bool starts_tag(const char* p, const char* e, const char (&tag)[N]) {
    constexpr std::size_t n = N - 1;
    return static_cast<std::size_t>(e - p) > n && std::memcmp(p, tag, n) == 0 &&
           (is_space(p[n]) || p[n] == '/' || p[n] == '>');
}

// The attributes of a start tag from just after its name to past its '>';
// `closed` for "/>". Only what pugixml reads the same way: names of name
// characters, '=', a quoted value without NUL (the chunk holds no '&'),
// white space between attributes. Anything else is Refused. Each attribute
// goes to on(name, value, known), which returns the field it fills; with a
// `layout`, an attribute whose bytes up to its value repeat the last tag's
// comes with its field as `known` (else -2) and no name.
template <class Layout, class F>
const char* scan_attributes(const char* p, const char* e, bool& closed, Layout* layout, F&& on) {
    std::size_t k = 0;
    const auto value_from = [&](const char*& q) {
        const char quote = q[-1];
        const char* v0 = q;
        while (q < e && *q != quote && *q != '\0') ++q;
        if (q == e || *q != quote) throw Refused{};
        return std::string_view(v0, static_cast<std::size_t>(q++ - v0));
    };
    for (;;) {
        if (layout && k < layout->prefix.size()) {
            const auto& pre = layout->prefix[k];
            if (static_cast<std::size_t>(e - p) > pre.size() && std::memcmp(p, pre.data(), pre.size()) == 0) {
                p += pre.size();
                on(std::string_view(), value_from(p), layout->field[k]);
                ++k;
                continue;
            }
        }
        if (p == e) throw Refused{};
        if (*p == '>') {
            closed = false;
            return p + 1;
        }
        if (*p == '/') {
            if (e - p < 2 || p[1] != '>') throw Refused{};
            closed = true;
            return p + 2;
        }
        if (!is_space(*p)) throw Refused{};
        const char* a0 = p;
        p = skip_space(p, e);
        if (p == e) throw Refused{};
        if (*p == '>' || *p == '/') continue;
        if (!is_name_start(*p)) throw Refused{};
        const char* n0 = p++;
        while (p < e && is_name_char(*p)) ++p;
        const std::string_view name(n0, static_cast<std::size_t>(p - n0));
        p = skip_space(p, e);
        if (p == e || *p != '=') throw Refused{};
        p = skip_space(p + 1, e);
        if (p == e || (*p != '"' && *p != '\'')) throw Refused{};
        ++p;
        const char* pre_end = p;
        const int field = on(name, value_from(p), -2);
        if (layout) {
            layout->prefix.resize(k);
            layout->field.resize(k);
            layout->prefix.emplace_back(a0, pre_end);
            layout->field.push_back(field);
        }
        ++k;
    }
}

// Exact fast path for the plain decimals SUMO prints ("-12.34"): with at
// most 15 significant digits the mantissa and 10^k are exact doubles, and
// one IEEE division rounds correctly, so the result equals std::from_chars.
// Anything else (exponents, more digits, junk) returns false.
bool fast_decimal(const char* s, const char* e, double& out) {
    static constexpr double pow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                       1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const bool neg = s < e && *s == '-';
    if (neg) ++s;
    std::uint64_t m = 0;
    int digits = 0, frac = 0;
    const char* d0 = s;
    while (s < e && static_cast<unsigned>(*s - '0') < 10u) {
        m = m * 10 + static_cast<unsigned>(*s - '0');
        ++s;
        ++digits;
    }
    if (s == d0) return false;
    if (s < e && *s == '.') {
        ++s;
        const char* f0 = s;
        while (s < e && static_cast<unsigned>(*s - '0') < 10u) {
            m = m * 10 + static_cast<unsigned>(*s - '0');
            ++s;
            ++digits;
            ++frac;
        }
        if (s == f0) return false;
    }
    if (s != e || digits > 15) return false;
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

void Chunk::reset() {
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
    layout.prefix.clear();
    layout.field.clear();
}

void Chunk::refuse() const {
    if (scanning) throw Refused{};
}

void Chunk::parse() {
    reset();
    try {
        if (size == 0) return;
        // Entity decoding costs time on every value; most FCD has no '&' at all.
        const bool escapes = std::memchr(data, '&', size) != nullptr;
        if (!escapes && !dom_only && scan()) return;
        reset();
        parse_dom(escapes);
    } catch (...) {
        error = std::current_exception();
        error_after_boundary = at_boundary;
    }
}

std::uint64_t Chunk::offset_of(const char* p) const {
    if (p >= data && p <= data + size) return offset + static_cast<std::uint64_t>(p - data);
    return offset;
}

double Chunk::number(std::string_view value, const char* attr, const char* element, std::string_view id) {
    const char* b = value.data();
    const char* e = b + value.size();
    double d = 0.0;
    if (fast_decimal(b, e, d)) return d;
    const auto [ptr, ec] = std::from_chars(b, e, d);
    if (ec != std::errc() || ptr != e || !std::isfinite(d) || b == e) {
        refuse();
        const char* what = (ec == std::errc() && ptr == e && b != e) ? "not a finite number" : "not a number";
        if (id.data())
            throw Error(fmt::format("cannot parse attribute '{}' of {} '{}' at {}: '{}' is {}", attr, element, id,
                                    where_ptr(b), value, what));
        throw Error(fmt::format("cannot parse attribute '{}' of {} at {}: '{}' is {}", attr, element, where_ptr(b),
                                value, what));
    }
    return d;
}

// The chunk as SUMO writes it, read without building a DOM: white space,
// <timestep> elements with their time, <vehicle .../> records in them.
// False (nothing kept) at anything else, an error included: pugixml's DOM
// then reads the chunk, so what is accepted and every message stay its.
bool Chunk::scan() {
    scanning = true;
    try {
        const char* p = data;
        const char* e = data + size;
        for (;;) {
            p = skip_space(p, e);
            if (p == e) break;
            if (!starts_tag(p, e, "<timestep")) throw Refused{};
            const char* lt = p;
            std::string_view time_text;
            bool closed = false;
            p = scan_attributes(p + 9, e, closed, static_cast<Layout*>(nullptr),
                                [&](std::string_view name, std::string_view value, int) {
                                    if (name == "time") time_text = value;
                                    else note_ignored(ignored_attributes, std::string("timestep/").append(name));
                                    return 0;
                                });
            const double t = begin_step(time_text, lt);
            const std::uint64_t step_no = steps;
            while (!closed) {
                p = skip_space(p, e);
                if (starts_tag(p, e, "<vehicle")) {
                    const char* vlt = p;
                    RecordText r;
                    bool empty = false;
                    p = scan_attributes(p + 8, e, empty, &layout,
                                        [&](std::string_view name, std::string_view value, int known) {
                                            const int f = known != -2 ? known : RecordText::field_of(name);
                                            if (f >= 0) r.v[f] = value;
                                            else if (known == -2) note_ignored(ignored_attributes, name);
                                            return f;
                                        });
                    if (!empty) throw Refused{};
                    record(r, vlt, step_no);
                } else if (e - p >= 10 && std::memcmp(p, "</timestep", 10) == 0) {
                    p = skip_space(p + 10, e);
                    if (p == e || *p != '>') throw Refused{};
                    ++p;
                    closed = true;
                } else {
                    throw Refused{};
                }
            }
            end_step(t);
        }
    } catch (const Refused&) {
        scanning = false;
        return false;
    }
    scanning = false;
    return true;
}

void Chunk::parse_dom(bool escapes) {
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
    std::string_view time_text;
    for (pugi::xml_attribute a = ts.first_attribute(); a; a = a.next_attribute()) {
        if (std::strcmp(a.name(), "time") == 0)
            time_text = a.value();
        else
            note_ignored(ignored_attributes, std::string("timestep/") + a.name());
    }
    const double t = begin_step(time_text, ts.name() - 1);
    const std::uint64_t step_no = steps;
    for (pugi::xml_node v = ts.first_child(); v; v = v.next_sibling()) {
        if (v.type() != pugi::node_element) continue;
        if (std::strcmp(v.name(), "vehicle") != 0) {
            note_ignored(ignored_elements, std::string("timestep/") + v.name());
            continue;
        }
        RecordText r;
        for (pugi::xml_attribute a = v.first_attribute(); a; a = a.next_attribute()) {
            const int f = RecordText::field_of(a.name());
            if (f >= 0) r.v[f] = a.value();
            else note_ignored(ignored_attributes, a.name());
        }
        record(r, v.name() - 1, step_no);
    }
    end_step(t);
}

double Chunk::begin_step(std::string_view time_text, const char* lt) {
    if (!time_text.data()) {
        refuse();
        throw Error(fmt::format("cannot find attribute 'time' of the timestep at {}", where_ptr(lt)));
    }
    const double t = number(time_text, "time", "timestep", {});
    if (steps == 0) {
        // The first step's order against the previous chunk is checked
        // when the chunks are merged, here in the file.
        first_time = t;
        first_time_text = time_text;
        first_step_offset = offset_of(lt);
        at_boundary = true;
    } else {
        if (!(t > last_time)) {
            refuse();
            throw Error(fmt::format("cannot accept the timestep t={} at {}: time does not increase (previous "
                                    "timestep t={})",
                                    time_text, where_ptr(lt), last_time_text));
        }
        diffs.push_back(step_difference(t, std::string(time_text), last_time, last_time_text));
    }
    last_time = t;
    last_time_text = time_text;
    ++steps;  // 1-based mark for seen_in_step
    step_first = batch.records();
    order.clear();
    pending.clear();
    return t;
}

void Chunk::end_step(double t) {
    // Leaders named before their own record in this step.
    for (const auto& p : pending) {
        bool added = false;
        const auto li = vehicles.intern(p.id, added);
        if (added) add_vehicle_slot("");
        batch.leader[p.record] = li;
    }
    const auto n = batch.records() - step_first;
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

int Chunk::RecordText::field_of(std::string_view name) {
    switch (name.empty() ? '\0' : name[0]) {
    case 'x':
        if (name.size() == 1) return x;
        break;
    case 'y':
        if (name.size() == 1) return y;
        break;
    case 'i':
        if (name == "id") return id;
        break;
    case 'p':
        if (name == "pos") return pos;
        break;
    case 't':
        if (name == "type") return type;
        break;
    case 's':
        if (name == "speed") return speed;
        break;
    case 'a':
        if (name == "angle") return angle;
        if (name == "acceleration") return accel;
        break;
    case 'l':
        if (name == "lane") return lane;
        if (name == "leaderID") return leader;
        if (name == "leaderGap") return lgap;
        if (name == "leaderSpeed") return lspeed;
        break;
    default:
        break;
    }
    return -1;
}

void Chunk::record(const RecordText& r, const char* lt, std::uint64_t step_no) {
    const auto& [id, type, lane, leader, x, y, speed, angle, pos, accel, lgap_text, lspeed_text] = r.v;
    if (!id.data()) {
        refuse();
        throw Error(fmt::format("cannot find attribute 'id' of the vehicle at {}", where_ptr(lt)));
    }
    for (const auto& [value, attr] : {std::pair{x, "x"}, std::pair{y, "y"}, std::pair{speed, "speed"}})
        if (!value.data()) {
            refuse();
            throw Error(fmt::format("cannot find attribute '{}' of vehicle '{}' at {}", attr, id, where_ptr(lt)));
        }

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
    if (type.data()) base = type.substr(0, type.find('@'));  // bluelight renames: car@veh.12
    if (added) add_vehicle_slot(base);
    else if (types[vi].empty() && !base.empty()) types[vi] = base;
    if (seen_in_step[vi] == step_no) {
        refuse();
        throw Error(fmt::format("cannot accept vehicle '{}' at {}: it appears twice in the timestep t={}", id,
                                where_ptr(lt), last_time_text));
    }
    seen_in_step[vi] = step_no;

    const auto num = [&](std::string_view value, const char* attr) { return number(value, attr, "vehicle", id); };
    unsigned present = 0;
    batch.vehicle.push_back(vi);
    batch.x.push_back(num(x, "x"));
    batch.y.push_back(num(y, "y"));
    batch.speed.push_back(num(speed, "speed"));
    if (angle.data()) present |= attr_angle;
    batch.angle.push_back(angle.data() ? num(angle, "angle") : nan);
    if (pos.data()) present |= attr_pos;
    batch.pos.push_back(pos.data() ? num(pos, "pos") : nan);
    if (accel.data()) present |= attr_acceleration;
    batch.acceleration.push_back(accel.data() ? num(accel, "acceleration") : nan);
    if (type.data()) present |= attr_type;

    std::int32_t li = -1;
    if (lane.data()) {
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
    const bool lgap = lgap_text.data(), lspeed = lspeed_text.data();
    if (leader.data() || lgap || lspeed) present |= attr_leader;
    if (!leader.empty()) {
        const auto c = leader_cache[vi];
        if (c >= 0 && vehicles.names()[c] == leader) {
            ldr = c;
        } else {
            ldr = vehicles.find(leader);
            if (ldr < 0) pending.push_back({batch.records() - 1, leader});
            else leader_cache[vi] = ldr;
        }
        if (lgap) gap = num(lgap_text, "leaderGap");
        if (lspeed) lsp = num(lspeed_text, "leaderSpeed");
    } else if (!leader.data()) {
        // Without leaderID the numbers stand for themselves, except SUMO's
        // "no leader" pair -1, -1, which is never stored.
        if (lgap) gap = num(lgap_text, "leaderGap");
        if (lspeed) lsp = num(lspeed_text, "leaderSpeed");
        if (gap == -1.0 && lsp == -1.0) gap = lsp = nan;
    } else {
        // leaderID="": no leader; SUMO's -1 placeholders must still be numbers.
        if (lgap) num(lgap_text, "leaderGap");
        if (lspeed) num(lspeed_text, "leaderSpeed");
    }
    batch.leader.push_back(ldr);
    batch.leader_gap.push_back(gap);
    batch.leader_speed.push_back(lsp);
    present_seen |= present;
}

} // namespace davn::ingest::detail
