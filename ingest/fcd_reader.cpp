// SPDX-License-Identifier: MIT
#include "ingest/fcd_reader.hpp"

#include "common/error.hpp"
#include "common/log.hpp"
#include "common/text.hpp"
#include "ingest/chunk_pool.hpp"
#include "ingest/fcd_chunk.hpp"
#include "ingest/fcd_tail.hpp"
#include "ingest/source.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <thread>

namespace davn::ingest {

using namespace detail;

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
        here->dom_only = options.dom;
        // By default one worker per core: reading and hashing, and writing,
        // take well under a core each and share the cores with the workers.
        const unsigned cores = std::thread::hardware_concurrency();
        // At most 8: each slot may hold a timestep of up to max_buffer_bytes.
        const unsigned threads = std::min(8u, options.threads != 0 ? options.threads : std::max(1u, cores));
        if (threads > 1) pool = std::make_unique<ChunkPool>(namer, threads, options.dom);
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
            const auto tail = read_tail(buf.data(), buf.data() + len);
            if (tail.closed) {
                parse_chunk(buf.data(), *tail.closed, handler);
                break;
            }
            // Cut short: keep the timesteps that are complete.
            summary.truncated = true;
            const std::uint64_t end_offset = buf_offset + len;
            parse_chunk(buf.data(), tail.complete, handler);
            consume(tail.complete);
            parse_chunk(buf.data(), tail.last, handler);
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
