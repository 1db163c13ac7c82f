// SPDX-License-Identifier: MIT
#include "ingest/fcd_reader.hpp"

#include "common/error.hpp"
#include "common/log.hpp"
#include "common/text.hpp"
#include "ingest/source.hpp"

#include <fmt/format.h>
#include <pugixml.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <limits>
#include <mutex>
#include <pthread.h>
#include <thread>
#include <optional>
#include <unordered_map>

namespace davn::ingest {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// The largest timestep (or prolog) held at once: far above any real FCD
// (300 vehicles take about 60 KB), low enough to bound memory on bad input.
constexpr std::size_t max_buffer_bytes = std::size_t{64} << 20;

// In-place, no conversions beyond entity escapes: values keep pointing into
// our buffer, which gives every error its byte offset for free.
constexpr unsigned parse_flags = pugi::parse_escapes | pugi::parse_fragment;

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

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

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

// Start of the last "<timestep" in [b, e), or e. A plain backward scan: it
// stops within the last timestep of a chunk, and it stays linear under the
// sanitizers (whose memrchr checks the whole region at every call).
const char* last_timestep_start(const char* b, const char* e) {
    static constexpr char tag[] = "<timestep";
    constexpr std::size_t n = sizeof(tag) - 1;
    for (const char* q = e; q-- > b;) {
        if (*q == '<' && static_cast<std::size_t>(e - q) > n && std::memcmp(q, tag, n) == 0 &&
            (is_space(q[n]) || q[n] == '>' || q[n] == '/'))
            return q;
    }
    return e;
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

// The difference of two steps' times rounded to the printed digits:
// "1000.40" - "1000.00" is 0.4, not 0.40000000000009095.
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

const char* find(const char* b, const char* e, std::string_view what) {
    const auto it = std::search(b, e, what.begin(), what.end());
    return it;
}

} // namespace

void FcdBatch::clear() noexcept {
    RecordColumns::clear();
    time.clear();
    count.clear();
}

std::vector<std::string> attribute_names(unsigned present) {
    static constexpr std::pair<unsigned, const char*> names[] = {
        {attr_angle, "angle"}, {attr_type, "type"}, {attr_pos, "pos"}, {attr_lane, "lane"},
        {attr_acceleration, "acceleration"}, {attr_leader, "leader"}};
    std::vector<std::string> out;
    for (const auto& [bit, name] : names)
        if (present & bit) out.emplace_back(name);
    return out;
}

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
    void parse() {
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

private:
    pugi::xml_document doc;
    std::vector<std::uint64_t> seen_in_step;  // per vehicle: 1 + last step number
    std::vector<std::int32_t> lane_cache, leader_cache;
    struct Pending {
        std::size_t record;
        const char* id;
    };
    std::vector<Pending> pending;
    std::vector<std::int32_t> order, prev_order;  // vehicles of this and the previous step
    std::size_t step_first = 0;
    bool at_boundary = false;

    std::uint64_t offset_of(const char* p) const {
        if (p >= data && p <= data + size) return offset + static_cast<std::uint64_t>(p - data);
        return offset;
    }
    std::string where_ptr(const char* p) const { return namer.where(offset_of(p)); }
    // An element's place: its '<', just before the name pugixml points at.
    std::string where_node(pugi::xml_node n) const { return where_ptr(n.name() - 1); }

    // ---- numbers
    double number(const char* value, const char* attr, pugi::xml_node v, const char* id) {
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

    // ---- the chunk's timesteps
    void parse_all() {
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

    void timestep(pugi::xml_node ts) {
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

    void add_vehicle_slot(std::string_view type) {
        types.emplace_back(type);
        seen_in_step.push_back(0);
        lane_cache.push_back(-1);
        leader_cache.push_back(-1);
    }

    void record(pugi::xml_node v, std::uint64_t step_no) {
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

};

// Parses chunks on worker threads, a few ahead of the merge: chunks are
// handed out and taken back in file order, and memory stays bounded by the
// number of slots.
class ChunkPool {
public:
    ChunkPool(const Namer& namer, unsigned workers) {
        for (unsigned i = 0; i < 2 * workers + 1; ++i) m_slots.push_back({std::make_unique<Chunk>(namer), State::free});
        for (unsigned i = 0; i < workers; ++i)
            m_threads.emplace_back([this] {
                pthread_setname_np(pthread_self(), "davn-parse");
                work();
            });
    }
    ~ChunkPool() {
        {
            std::lock_guard lock(m_mutex);
            m_stop = true;
        }
        m_cv.notify_all();
        for (auto& t : m_threads) t.join();
    }
    ChunkPool(const ChunkPool&) = delete;
    ChunkPool& operator=(const ChunkPool&) = delete;

    bool full() const { return m_held == m_slots.size(); }
    bool empty() const { return m_held == 0; }

    // Queues a copy of [b, b + n) at `offset`; the pool must not be full.
    void submit(const char* b, std::size_t n, std::uint64_t offset) {
        auto& slot = m_slots[m_next_in];
        auto& c = *slot.chunk;
        if (c.text.size() < n) c.text.resize(n);  // grows once, reused after
        std::memcpy(c.text.data(), b, n);
        c.data = c.text.data();
        c.size = n;
        c.offset = offset;
        {
            std::lock_guard lock(m_mutex);
            slot.state = State::queued;
            m_queue.push_back(m_next_in);
        }
        m_cv.notify_all();
        m_next_in = (m_next_in + 1) % m_slots.size();
        ++m_held;
    }

    // The oldest chunk, once parsed (`wait`), or nullptr when it is not yet.
    Chunk* oldest(bool wait) {
        if (m_held == 0) return nullptr;
        std::unique_lock lock(m_mutex);
        auto& slot = m_slots[m_next_out];
        if (wait) m_cv.wait(lock, [&] { return slot.state == State::parsed; });
        return slot.state == State::parsed ? slot.chunk.get() : nullptr;
    }
    // Frees the oldest chunk's slot, once merged.
    void release() {
        {
            std::lock_guard lock(m_mutex);
            m_slots[m_next_out].state = State::free;
        }
        m_next_out = (m_next_out + 1) % m_slots.size();
        --m_held;
    }

private:
    enum class State { free, queued, parsing, parsed };
    struct Slot {
        std::unique_ptr<Chunk> chunk;
        State state;
    };

    void work() {
        for (;;) {
            std::unique_lock lock(m_mutex);
            m_cv.wait(lock, [&] { return m_stop || !m_queue.empty(); });
            if (m_stop) return;
            const auto i = m_queue.front();
            m_queue.pop_front();
            m_slots[i].state = State::parsing;
            lock.unlock();
            m_slots[i].chunk->parse();
            lock.lock();
            m_slots[i].state = State::parsed;
            m_cv.notify_all();
        }
    }

    std::vector<Slot> m_slots;
    std::size_t m_next_in = 0, m_next_out = 0, m_held = 0;  // the merging thread's alone
    std::deque<std::size_t> m_queue;
    std::mutex m_mutex;
    std::condition_variable m_cv;
    bool m_stop = false;
    std::vector<std::thread> m_threads;
};

struct FcdReader::Impl {
    std::filesystem::path path;
    FcdOptions options;
    FcdSummary summary;
    std::shared_ptr<ByteSource> stream;
    std::string_view memory;  // parse_fcd_text: the whole document
    std::size_t memory_pos = 0;
    bool read_done = false;

    std::vector<char> buf;
    std::size_t len = 0;         // bytes in buf
    std::uint64_t buf_offset = 0;  // offset of buf[0] in the uncompressed XML
    bool input_eof = false;

    Namer namer;
    std::optional<Chunk> here;        // a chunk parsed on this thread
    std::unique_ptr<ChunkPool> pool;  // chunks parsed on workers
    Interner vehicles, lanes;
    std::vector<std::string> types;
    std::vector<double> step_times;
    std::vector<std::int32_t> vehicle_map, lane_map;  // a chunk's numbers -> the file's
    bool merge_failed = false;
    std::vector<std::string> ignored_attributes, ignored_elements;
    std::string last_time_text;
    bool have_time = false;
    double last_time = 0.0;

    // ---- places and messages
    std::string name() const { return memory.data() ? std::string("<memory>") : display_name(path); }

    std::string where_abs(std::uint64_t offset) const { return namer.where(offset); }

    std::uint64_t offset_of(const char* p) const {
        if (p >= buf.data() && p <= buf.data() + len)
            return buf_offset + static_cast<std::uint64_t>(p - buf.data());
        return buf_offset;
    }
    std::string where_ptr(const char* p) const { return where_abs(offset_of(p)); }

    // ---- chunks
    void start_chunks() {
        namer.path = &path;
        namer.memory = memory;
        here.emplace(namer);
        // By default the cores left over by the reading and writing threads.
        const unsigned cores = std::thread::hardware_concurrency();
        // At most 8: each slot may hold a timestep of up to max_buffer_bytes.
        const unsigned threads =
            std::min(8u, options.threads != 0 ? options.threads : (cores > 3 ? cores - 2 : 1));
        if (threads > 1) pool = std::make_unique<ChunkPool>(namer, threads);
    }

    // Parses the complete timesteps [b, b + n) of the buffer and hands them
    // on in file order: on the workers when there are, else here.
    void parse_chunk(char* b, std::size_t n, FcdHandler& handler) {
        if (n == 0) return;
        if (pool) {
            while (pool->full()) merge_oldest(handler, true);
            pool->submit(b, n, offset_of(b));
            while (merge_oldest(handler, false)) {
            }
            return;
        }
        auto& c = *here;
        c.data = b;
        c.size = n;
        c.offset = offset_of(b);
        c.parse();
        merge(c, handler);
    }

    bool merge_oldest(FcdHandler& handler, bool wait) {
        Chunk* c = pool->oldest(wait);
        if (!c) return false;
        pool->release();  // the slot is reused only by a later submit
        merge(*c, handler);
        return true;
    }

    // Merges every chunk handed out; the first error in the file is thrown.
    void drain(FcdHandler& handler) {
        if (!pool) return;
        while (!pool->empty()) merge_oldest(handler, true);
    }

    void merge(Chunk& c, FcdHandler& handler) {
        try {
            merge_into(c, handler);
        } catch (...) {
            merge_failed = true;
            throw;
        }
    }

    void merge_into(Chunk& c, FcdHandler& handler) {
        if (c.error && !c.error_after_boundary) std::rethrow_exception(c.error);
        if (c.steps > 0 && have_time && !(c.first_time > last_time))
            throw Error(fmt::format("cannot accept the timestep t={} at {}: time does not increase (previous "
                                    "timestep t={})",
                                    c.first_time_text, where_abs(c.first_step_offset), last_time_text));
        if (c.error) std::rethrow_exception(c.error);
        for (std::uint64_t j = 0; j < c.steps; ++j) {
            if (summary.steps >= 1) {
                const double diff =
                    j == 0 ? step_difference(c.first_time, c.first_time_text, last_time, last_time_text)
                           : c.diffs[j - 1];
                if (summary.steps == 1) summary.step_length = diff;
                else if (std::abs(diff - summary.step_length) > 1e-9) summary.uniform_steps = false;
            }
            if (summary.steps == 0) summary.first_time = c.first_time;
            ++summary.steps;
        }
        if (c.steps > 0) {
            summary.last_time = last_time = c.last_time;
            last_time_text = c.last_time_text;
            have_time = true;
        }
        // The chunk's numbers become the file's, in the chunk's order of
        // first appearance: the order one pass over the file numbers them in.
        vehicle_map.resize(c.vehicles.names().size());
        for (std::size_t i = 0; i < vehicle_map.size(); ++i) {
            bool added = false;
            const auto g = vehicles.intern(c.vehicles.names()[i], added);
            if (added) types.push_back(c.types[i]);
            else if (types[g].empty() && !c.types[i].empty()) types[g] = c.types[i];
            vehicle_map[i] = g;
        }
        lane_map.resize(c.lanes.names().size());
        for (std::size_t i = 0; i < lane_map.size(); ++i) {
            bool added = false;
            lane_map[i] = lanes.intern(c.lanes.names()[i], added);
        }
        auto& batch = c.batch;
        for (auto& v : batch.vehicle) v = vehicle_map[v];
        for (auto& v : batch.leader)
            if (v >= 0) v = vehicle_map[v];
        for (auto& v : batch.lane)
            if (v >= 0) v = lane_map[v];
        summary.records += batch.records();
        summary.present |= c.present_seen;
        for (const auto& a : c.ignored_attributes) note_ignored(ignored_attributes, a);
        for (const auto& e : c.ignored_elements) note_ignored(ignored_elements, e);
        step_times.insert(step_times.end(), batch.time.begin(), batch.time.end());
        if (batch.steps() > 0) handler.on_batch(batch);
    }

    // ---- input
    std::size_t raw_read(char* dst, std::size_t n) {
        if (memory.data()) {
            const auto k = std::min(n, memory.size() - memory_pos);
            std::memcpy(dst, memory.data() + memory_pos, k);
            memory_pos += k;
            return k;
        }
        return stream->read(dst, n);
    }

    // Reads until the buffer is full or the input ends.
    void fill() {
        while (!input_eof && len < buf.size()) {
            const auto got = raw_read(buf.data() + len, buf.size() - len);
            if (got == 0)
                input_eof = true;
            else
                len += got;
        }
    }

    // Grows the buffer for a timestep (or prolog) larger than it, up to a
    // bound: memory stays bounded whatever the input.
    void grow() {
        if (buf.size() >= max_buffer_bytes) {
            throw Error(fmt::format("cannot read {} as FCD: no timestep boundary within {} MiB from {}", name(),
                                    max_buffer_bytes >> 20, where_abs(buf_offset)));
        }
        buf.resize(std::min(buf.size() * 2, max_buffer_bytes));
        fill();
    }

    // Drops the first n bytes of the buffer.
    void consume(std::size_t n) {
        std::memmove(buf.data(), buf.data() + n, len - n);
        len -= n;
        buf_offset += n;
    }

    // ---- prolog: declaration, comments, root start tag
    // Returns the offset just past the root start tag, or nullopt when the
    // buffer ends inside the prolog. Sets `self_closed` for <fcd-export/>.
    std::optional<std::size_t> parse_prolog(bool& self_closed) {
        const char* b = buf.data();
        const char* e = b + len;
        const char* p = b;
        if (e - p >= 3 && std::memcmp(p, "\xEF\xBB\xBF", 3) == 0) p += 3;
        for (;;) {
            while (p < e && is_space(*p)) ++p;
            if (p == e) return std::nullopt;
            if (*p != '<')
                throw Error(fmt::format("cannot parse XML at {}: expected '<' before the root element", where_ptr(p)));
            if (e - p < 4) return std::nullopt;
            if (p[1] == '?') {
                const char* q = find(p, e, "?>");
                if (q == e) return std::nullopt;
                p = q + 2;
            } else if (std::memcmp(p, "<!--", 4) == 0) {
                const char* q = find(p + 4, e, "-->");
                if (q == e) return std::nullopt;
                const std::string_view text(p + 4, static_cast<std::size_t>(q - p - 4));
                if (summary.sumo_version.empty() && text.find("SUMO") != std::string_view::npos) {
                    const auto v = text.find("Version ");
                    if (v != std::string_view::npos) {
                        auto s = text.substr(v + 8);
                        std::size_t k = 0;
                        while (k < s.size() && !is_space(s[k])) ++k;
                        summary.sumo_version = std::string(s.substr(0, k));
                    }
                }
                p = q + 3;
            } else if (p[1] == '!') {
                const char* q = std::find(p, e, '>');
                if (q == e) return std::nullopt;
                p = q + 1;
            } else {
                const char* n0 = p + 1;
                const char* n1 = n0;
                while (n1 < e && !is_space(*n1) && *n1 != '>' && *n1 != '/') ++n1;
                if (n1 == e) return std::nullopt;
                const std::string_view root(n0, static_cast<std::size_t>(n1 - n0));
                if (root != "fcd-export")
                    throw Error(fmt::format("cannot read {} as FCD: wrong root element <{}> at {} (expected <fcd-export>)",
                                            name(), root, where_ptr(p)));
                char quote = 0;
                for (const char* q = n1; q < e; ++q) {
                    if (quote) {
                        if (*q == quote) quote = 0;
                    } else if (*q == '"' || *q == '\'') {
                        quote = *q;
                    } else if (*q == '>') {
                        self_closed = q[-1] == '/';
                        return static_cast<std::size_t>(q + 1 - b);
                    } else if (*q == '<') {
                        throw Error(fmt::format("cannot parse XML at {}: unterminated start tag <fcd-export>",
                                                where_ptr(q)));
                    }
                }
                return std::nullopt;
            }
        }
    }

    [[noreturn]] void truncated_error(std::uint64_t end_offset) {
        if (!have_time)
            throw Error(fmt::format("truncated FCD before the first complete timestep: {} ends at {} without "
                                    "</fcd-export>",
                                    name(), where_abs(end_offset)));
        throw Error(fmt::format("truncated FCD after the last complete timestep t={}: {} ends at {} without "
                                "</fcd-export> (--allow-truncated keeps the complete timesteps)",
                                last_time_text, name(), where_abs(end_offset)));
    }

    void run(FcdHandler& handler) {
        if (read_done) throw Error("FcdReader::read called twice");
        read_done = true;
        start_chunks();
        try {
            run_chunks(handler);
        } catch (...) {
            // A chunk handed out before holds an earlier error, if any: it comes first.
            if (pool && !merge_failed) drain(handler);
            throw;
        }
    }

    void run_chunks(FcdHandler& handler) {
        buf.resize(std::max<std::size_t>(options.chunk_bytes, 4096));
        fill();
        if (len == 0) throw Error(fmt::format("cannot read {} as FCD: empty file", name()));

        bool self_closed = false;
        std::optional<std::size_t> body;
        for (;;) {
            if (std::all_of(buf.data(), buf.data() + len, is_space) && input_eof)
                throw Error(fmt::format("cannot read {} as FCD: empty file (only white space)", name()));
            body = parse_prolog(self_closed);
            if (body) break;
            if (input_eof) {
                summary.truncated = true;
                truncated_error(buf_offset + len);
            }
            grow();
        }
        consume(*body);
        if (self_closed) {
            // Only white space may follow, to the end of the input (read it
            // all: the reading thread waits for its blocks to be taken).
            for (;;) {
                fill();
                const char* b = buf.data();
                const char* bad = std::find_if(b, b + len, [](char c) { return !is_space(c); });
                if (bad != b + len)
                    throw Error(fmt::format("cannot parse XML at {}: content after the root element",
                                            where_abs(buf_offset + static_cast<std::uint64_t>(bad - b))));
                if (input_eof) break;
                consume(len);
            }
            finish();
            return;
        }

        for (;;) {
            fill();
            if (!input_eof) {
                const char* b = buf.data();
                const char* cut = last_timestep_start(b, b + len);
                if (cut == b + len || cut == b) {  // no boundary yet: a timestep bigger than the buffer
                    grow();
                    continue;
                }
                const auto n = static_cast<std::size_t>(cut - b);
                parse_chunk(buf.data(), n, handler);
                consume(n);
                continue;
            }
            // The end of the input: expect </fcd-export>, then only whitespace.
            // What is left is parsed here, after every chunk handed out.
            drain(handler);
            pool.reset();
            const char* b = buf.data();
            const char* e = b + len;
            const char* t = e;
            while (t > b && is_space(t[-1])) --t;
            const char* close = nullptr;
            if (t > b && t[-1] == '>') {
                const char* q = t - 1;
                while (q > b && is_space(q[-1])) --q;
                static constexpr std::string_view tag = "</fcd-export";
                if (static_cast<std::size_t>(q - b) >= tag.size() &&
                    std::memcmp(q - tag.size(), tag.data(), tag.size()) == 0)
                    close = q - tag.size();
            }
            if (close) {
                parse_chunk(buf.data(), static_cast<std::size_t>(close - b), handler);
                break;
            }
            // Cut short: keep the timesteps that are complete.
            summary.truncated = true;
            const std::uint64_t end_offset = buf_offset + len;
            const char* cut = last_timestep_start(b, e);
            if (cut != e) {
                const auto n = static_cast<std::size_t>(cut - b);
                parse_chunk(buf.data(), n, handler);
                consume(n);
                // The last timestep counts if it is closed.
                b = buf.data();
                e = b + len;
                const char* gt = std::find(b, e, '>');
                const char* end = nullptr;
                if (gt != e && gt[-1] == '/') {
                    end = gt + 1;
                } else {
                    const char* c = find(b, e, "</timestep>");
                    if (c != e) end = c + 11;
                }
                if (end) {
                    pugi::xml_document probe;
                    std::vector<char> copy(b, end);
                    if (probe.load_buffer_inplace(copy.data(), copy.size(), parse_flags, pugi::encoding_utf8))
                        parse_chunk(buf.data(), static_cast<std::size_t>(end - b), handler);
                }
            } else {
                // No timestep starts here; what precedes must still be well formed.
                parse_chunk(buf.data(), 0, handler);
            }
            if (!options.allow_truncated || !have_time) truncated_error(end_offset);
            warn("{} is truncated after the last complete timestep t={}; keeping {} complete timesteps", name(),
                 last_time_text, summary.steps);
            break;
        }
        finish();
    }

    void finish() {
        if (stream) {
            summary.sha256 = stream->sha256();
            summary.file_bytes = stream->file_bytes();
            summary.gzip = stream->gzip();
            if (stream->gzip_truncated() && !summary.truncated) {
                if (!options.allow_truncated)
                    throw Error(fmt::format("cannot decompress {}: the gzip stream ends without its end marker "
                                            "(the file was cut short)",
                                            name()));
                summary.truncated = true;
            }
        }
        summary.xml_bytes = buf_offset + len;
        if (summary.steps < 2) summary.step_length = nan;
        std::sort(ignored_attributes.begin(), ignored_attributes.end());
        std::sort(ignored_elements.begin(), ignored_elements.end());
        summary.ignored_attributes = ignored_attributes;
        summary.ignored_elements = ignored_elements;
        if (!ignored_attributes.empty())
            log("{}: ignoring attributes {}", name(), fmt::join(ignored_attributes, ", "));
        if (!ignored_elements.empty())
            log("{}: ignoring elements {}", name(), fmt::join(ignored_elements, ", "));
    }
};

FcdReader::FcdReader(std::filesystem::path path, FcdOptions options) : m_impl(std::make_unique<Impl>()) {
    m_impl->path = std::move(path);
    m_impl->options = options;
    m_impl->summary.file_name = display_name(m_impl->path);
    if (!m_impl->path.empty()) m_impl->stream = std::make_shared<ByteStream>(m_impl->path, options.prefetch);
}

FcdReader::FcdReader(std::filesystem::path path, std::shared_ptr<ByteSource> source, FcdOptions options)
    : m_impl(std::make_unique<Impl>()) {
    m_impl->path = std::move(path);
    m_impl->options = options;
    m_impl->summary.file_name = display_name(m_impl->path);
    m_impl->stream = std::move(source);
}

FcdReader::FcdReader(Text text, FcdOptions options) : m_impl(std::make_unique<Impl>()) {
    m_impl->options = options;
    m_impl->options.prefetch = false;
    m_impl->memory = text.text.data() ? text.text : std::string_view("", 0);
    m_impl->summary.file_name = "<memory>";
}

FcdReader::~FcdReader() = default;

void FcdReader::read(FcdHandler& handler) {
    try {
        m_impl->run(handler);
    } catch (const Error&) {
        // Corrupt gzip data often reaches the parser as garbage before zlib
        // notices: if the rest of the stream does not decompress, say that.
        if (m_impl->stream && m_impl->stream->gzip()) {
            std::vector<char> sink(1 << 16);
            while (m_impl->stream->read(sink.data(), sink.size()) > 0) {
            }
        }
        throw;
    }
}
const FcdSummary& FcdReader::summary() const noexcept { return m_impl->summary; }
const std::vector<std::string>& FcdReader::vehicle_ids() const noexcept { return m_impl->vehicles.names(); }
const std::vector<std::string>& FcdReader::vehicle_types() const noexcept { return m_impl->types; }
const std::vector<std::string>& FcdReader::lane_ids() const noexcept { return m_impl->lanes.names(); }
const std::vector<double>& FcdReader::step_times() const noexcept { return m_impl->step_times; }
std::int32_t FcdReader::find_vehicle(std::string_view id) const { return m_impl->vehicles.find(id); }

} // namespace davn::ingest
