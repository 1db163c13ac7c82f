// SPDX-License-Identifier: MIT
#pragma once

// The FCD reader's parser (ingest/fcd_reader.hpp): a chunk of complete
// timesteps parsed on its own, on any thread, and the scanning helpers the
// reader shares with it. Internal to ingest/.

#include "ingest/fcd_reader.hpp"
#include "ingest/source.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace davn::ingest::detail {

inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// The largest timestep (or prolog) held at once: far above any real FCD
// (300 vehicles take about 60 KB), low enough to bound memory on bad input.
inline constexpr std::size_t max_buffer_bytes = std::size_t{64} << 20;

// In-place, no conversions beyond entity escapes: values keep pointing into
// our buffer, which gives every error its byte offset for free.
inline constexpr unsigned parse_flags = pugi::parse_escapes | pugi::parse_fragment;

struct StringHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const noexcept { return std::hash<std::string_view>{}(s); }
};

// Strings numbered in order of first appearance.
class Interner {
public:
    std::int32_t find(std::string_view s) const {
        const auto it = m_index.find(s);
        return it == m_index.end() ? -1 : it->second;
    }
    std::int32_t intern(std::string_view s, bool& added) {
        const auto it = m_index.find(s);
        if (it != m_index.end()) {
            added = false;
            return it->second;
        }
        const auto i = static_cast<std::int32_t>(m_names.size());
        m_names.emplace_back(s);
        m_index.emplace(m_names.back(), i);
        added = true;
        return i;
    }
    const std::vector<std::string>& names() const noexcept { return m_names; }
    void clear() {
        m_index.clear();
        m_names.clear();
    }

private:
    std::vector<std::string> m_names;
    std::unordered_map<std::string, std::int32_t, StringHash, std::equal_to<>> m_index;
};

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Start of the last "<timestep" in [b, e), or e. A plain backward scan: it
// stops within the last timestep of a chunk, and it stays linear under the
// sanitizers (whose memrchr checks the whole region at every call).
inline const char* last_timestep_start(const char* b, const char* e) {
    static constexpr char tag[] = "<timestep";
    constexpr std::size_t n = sizeof(tag) - 1;
    for (const char* q = e; q-- > b;) {
        if (*q == '<' && static_cast<std::size_t>(e - q) > n && std::memcmp(q, tag, n) == 0 &&
            (is_space(q[n]) || q[n] == '>' || q[n] == '/'))
            return q;
    }
    return e;
}

inline const char* find(const char* b, const char* e, std::string_view what) {
    return std::search(b, e, what.begin(), what.end());
}

// The difference of two steps' times rounded to the printed digits:
// "1000.40" - "1000.00" is 0.4, not 0.40000000000009095.
double step_difference(double t, const std::string& text, double previous, const std::string& previous_text);

// Adds `what` to `list` unless it is there.
void note_ignored(std::vector<std::string>& list, std::string_view what);

// Names places of the uncompressed XML ("fcd.xml:1043:17"); safe to call
// from any thread.
struct Namer {
    const std::filesystem::path* path = nullptr;
    std::string_view memory;  // a document in memory: "<memory>:line:column"
    std::string where(std::uint64_t offset) const {
        return memory.data() ? place_in_text("<memory>", memory, offset) : ingest::where(*path, offset);
    }
};

// One chunk of complete timesteps, parsed on its own (on any thread): its
// records with vehicles and lanes numbered within the chunk in order of
// first appearance, and what the merge needs to go on with the file's
// checks. Merged in file order, chunks give what one pass over the file
// gives: the same numbers, batches, summary and first error.
struct Chunk {
    explicit Chunk(const Namer& n) : namer(n) {}
    const Namer& namer;

    // Input: [data, data + size), at `offset` in the XML; a worker's chunk
    // is a copy held in `text`.
    std::vector<char> text;
    char* data = nullptr;
    std::size_t size = 0;
    std::uint64_t offset = 0;

    // Results.
    FcdBatch batch;  // vehicle, leader and lane hold the chunk's own numbers
    Interner vehicles, lanes;
    std::vector<std::string> types;  // per vehicle: the first base type seen, "" for none
    std::uint64_t steps = 0;
    double first_time = 0.0, last_time = 0.0;
    std::string first_time_text, last_time_text;
    std::uint64_t first_step_offset = 0;
    std::vector<double> diffs;  // between the chunk's consecutive steps (step_difference)
    unsigned present_seen = 0;
    std::vector<std::string> ignored_attributes, ignored_elements;
    std::exception_ptr error;
    bool error_after_boundary = false;  // thrown after the first step's time was read

    // Parses the chunk; an error is kept in `error`, never thrown.
    void parse();
    // Parse with pugixml's DOM only (tests: the scan must give the same).
    bool dom_only = false;

private:
    // The texts of a record's attributes: pointers into the chunk, null
    // data when the attribute is absent.
    struct RecordText {
        enum Field { id, type, lane, leader, x, y, speed, angle, pos, accel, lgap, lspeed, fields };
        std::string_view v[fields];
        static int field_of(std::string_view name);  // -1: an attribute the reader ignores
    };
    // The attributes of the last <vehicle> scanned, in order: the bytes from
    // the previous value's end to the opening quote, and the field each fills.
    // A record that repeats them (SUMO writes them all alike) skips the names.
    struct Layout {
        std::vector<std::string> prefix;
        std::vector<int> field;
    };
    Layout layout;

    pugi::xml_document doc;
    std::vector<std::uint64_t> seen_in_step;  // per vehicle: 1 + last step number
    std::vector<std::int32_t> lane_cache, leader_cache;
    struct Pending {
        std::size_t record;
        std::string_view id;
    };
    std::vector<Pending> pending;
    std::vector<std::int32_t> order, prev_order;  // vehicles of this and the previous step
    std::size_t step_first = 0;
    bool at_boundary = false;
    bool scanning = false;  // in scan(): errors fall back to the DOM, which names them

    std::uint64_t offset_of(const char* p) const;
    std::string where_ptr(const char* p) const { return namer.where(offset_of(p)); }
    // An element's place: its '<', just before the name pugixml points at.
    std::string where_node(pugi::xml_node n) const { return where_ptr(n.name() - 1); }

    void reset();
    // The scan found what it leaves to the DOM (or an error): parse again.
    void refuse() const;

    // ---- numbers
    double number(std::string_view value, const char* attr, const char* element, std::string_view id);

    // ---- the chunk's timesteps, by the scan or by pugixml's DOM
    bool scan();
    void parse_dom(bool escapes);
    void timestep(pugi::xml_node ts);
    // A step's start (its time, at its '<'), its records, its end.
    double begin_step(std::string_view time_text, const char* lt);
    void record(const RecordText& r, const char* lt, std::uint64_t step_no);
    void end_step(double t);
    void add_vehicle_slot(std::string_view type);
};

} // namespace davn::ingest::detail
