// SPDX-License-Identifier: MIT
#include "ingest/source.hpp"

#include "common/error.hpp"
#include "common/handover.hpp"
#include "common/sha256.hpp"

#include <fmt/format.h>
#include <isa-l/igzip_lib.h>

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <fcntl.h>
#include <mutex>
#include <pthread.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace davn::ingest {

namespace {

constexpr std::size_t raw_block = 1 << 20;        // compressed/plain read() size
constexpr std::size_t prefetch_block = 512 << 10; // one hand-over block
constexpr std::size_t prefetch_blocks = 8;         // blocks in flight

class Fd {
public:
    explicit Fd(const std::filesystem::path& path) : m_path(path) {
        m_fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (m_fd < 0)
            throw Error(fmt::format("cannot open '{}': {}", path.string(), std::strerror(errno)));
    }
    ~Fd() {
        if (m_fd >= 0) ::close(m_fd);
    }
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;

    std::size_t read(unsigned char* dst, std::size_t n) {
        for (;;) {
            const auto got = ::read(m_fd, dst, n);
            if (got >= 0) return static_cast<std::size_t>(got);
            if (errno == EINTR) continue;
            throw Error(fmt::format("cannot read '{}': {}", m_path.string(), std::strerror(errno)));
        }
    }

private:
    std::filesystem::path m_path;
    int m_fd = -1;
};

// What an ISA-L inflate error means, in zlib's words where it has them.
const char* isal_error(int rc) {
    switch (rc) {
    case ISAL_INVALID_BLOCK: return "invalid block type";
    case ISAL_INVALID_SYMBOL: return "invalid code";
    case ISAL_INVALID_LOOKBACK: return "invalid distance too far back";
    case ISAL_INVALID_WRAPPER: return "incorrect header check";
    case ISAL_UNSUPPORTED_METHOD: return "unknown compression method";
    case ISAL_INCORRECT_CHECKSUM: return "incorrect data check";
    case ISAL_NEED_DICT: return "need dictionary";
    default: return "unknown error";
    }
}

} // namespace

std::string display_name(const std::filesystem::path& path) {
    auto name = path.filename().string();
    return name.empty() ? path.string() : name;
}

bool is_gzip(const std::filesystem::path& path) {
    Fd fd(path);
    unsigned char magic[2] = {0, 0};
    std::size_t got = 0;
    while (got < 2) {
        const auto n = fd.read(magic + got, 2 - got);
        if (n == 0) break;
        got += n;
    }
    return got == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
}

struct ByteStream::Impl {
    // --- producer side (the prefetch thread, or the caller without one)
    std::filesystem::path path;
    Fd fd;
    bool gz = false;
    bool gz_truncated = false;
    bool gz_open = false;   // inside a gzip member
    bool eof = false;       // no more uncompressed bytes
    inflate_state z{};  // ISA-L: several times zlib's speed (bench_ingest compress)
    std::vector<unsigned char> raw;
    std::size_t raw_pos = 0, raw_len = 0;
    bool raw_eof = false;
    std::uint64_t raw_offset = 0;   // file bytes consumed before raw[0]
    Sha256 sha;
    std::string digest;
    std::uint64_t bytes = 0;

    // --- prefetch hand-over: blocks go round between the two threads
    struct Block {
        std::vector<char> data;
        std::size_t len = 0;  // 0: the end of the bytes
    };
    bool prefetch = false;
    std::thread worker;
    Handover<Block> full{prefetch_blocks}, spare{prefetch_blocks};
    std::optional<Block> current;  // the block being read
    std::size_t cur_pos = 0;       // the reader's position in it
    bool ended = false;            // the end block was read
    std::mutex done_mutex;
    std::condition_variable done_cv;
    bool done = false;             // the producer ended: its facts are final

    Impl(const std::filesystem::path& p) : path(p), fd(p), raw(raw_block) {}

    ~Impl() {
        if (worker.joinable()) {
            spare.close();  // the producer stops at its next block
            full.stop();
            worker.join();
        }
    }

    bool fill_raw() {
        if (raw_eof) return false;
        raw_offset += raw_len;
        raw_pos = 0;
        raw_len = fd.read(raw.data(), raw.size());
        if (raw_len == 0) {
            raw_eof = true;
            digest = sha.hex_digest();
            return false;
        }
        sha.update(std::span(reinterpret_cast<const std::byte*>(raw.data()), raw_len));
        bytes += raw_len;
        return true;
    }

    void start() {
        fill_raw();
        gz = raw_len >= 2 && raw[0] == 0x1f && raw[1] == 0x8b;
        if (gz) {
            isal_inflate_init(&z);
            z.crc_flag = ISAL_GZIP;
            gz_open = true;
        }
    }

    [[noreturn]] void corrupt(const char* what) {
        const std::uint64_t at = raw_offset + raw_pos;
        throw Error(fmt::format("cannot decompress {}: corrupt gzip data at compressed byte offset {} ({})",
                                display_name(path), at, what ? what : "unknown error"));
    }

    // Fills dst with up to n uncompressed bytes; 0 at the end.
    std::size_t produce(char* dst, std::size_t n) {
        std::size_t out = 0;
        while (out < n && !eof) {
            if (!gz) {
                if (raw_pos == raw_len && !raw_eof && n - out >= raw.size()) {
                    // Large reads go straight to the caller: one copy less.
                    const auto got = fd.read(reinterpret_cast<unsigned char*>(dst + out), n - out);
                    if (got == 0) {
                        raw_eof = true;
                        digest = sha.hex_digest();
                        eof = true;
                        break;
                    }
                    sha.update(std::span(reinterpret_cast<const std::byte*>(dst + out), got));
                    bytes += got;
                    out += got;
                    continue;
                }
                if (raw_pos == raw_len && !fill_raw()) {
                    eof = true;
                    break;
                }
                const auto k = std::min(n - out, raw_len - raw_pos);
                std::memcpy(dst + out, raw.data() + raw_pos, k);
                raw_pos += k;
                out += k;
                continue;
            }
            if (raw_pos == raw_len && !fill_raw()) {
                if (gz_open) gz_truncated = true;
                eof = true;
                break;
            }
            if (!gz_open) {
                // Another gzip member may follow (concatenated .gz files, davn's own).
                if (raw[raw_pos] != 0x1f) corrupt("unexpected bytes after the gzip stream");
                isal_inflate_reset(&z);
                z.crc_flag = ISAL_GZIP;
                gz_open = true;
            }
            z.next_in = raw.data() + raw_pos;
            z.avail_in = static_cast<std::uint32_t>(raw_len - raw_pos);
            z.next_out = reinterpret_cast<std::uint8_t*>(dst + out);
            z.avail_out = static_cast<std::uint32_t>(n - out);
            const int rc = isal_inflate(&z);
            const std::size_t used = (raw_len - raw_pos) - z.avail_in;
            const std::size_t made = (n - out) - z.avail_out;
            raw_pos += used;
            out += made;
            if (rc < 0 || rc == ISAL_NEED_DICT) corrupt(isal_error(rc));
            if (z.block_state == ISAL_BLOCK_FINISH) gz_open = false;
            else if (used == 0 && made == 0 && raw_pos < raw_len) corrupt("no progress");
        }
        return out;
    }

    void run_worker() {
        try {
            while (auto b = spare.pop()) {
                b->len = produce(b->data.data(), b->data.size());
                const bool end = b->len == 0;
                if (!full.push(std::move(*b)) || end) break;
            }
        } catch (...) {
            full.fail(std::current_exception());
        }
        std::lock_guard lock(done_mutex);
        done = true;
        done_cv.notify_all();
    }

    std::size_t consume(char* dst, std::size_t n) {
        std::size_t out = 0;
        while (out < n && !ended) {
            if (!current) {
                current = full.pop();
                cur_pos = 0;
                if (!current || current->len == 0) {
                    ended = true;
                    current.reset();
                    break;
                }
            }
            const auto k = std::min(n - out, current->len - cur_pos);
            std::memcpy(dst + out, current->data.data() + cur_pos, k);
            cur_pos += k;
            out += k;
            if (cur_pos == current->len) {
                spare.push(std::move(*current));
                current.reset();
            }
        }
        return out;
    }

    void wait_done() {
        if (!prefetch) return;
        std::unique_lock lock(done_mutex);
        done_cv.wait(lock, [&] { return done; });
    }
};

ByteStream::ByteStream(const std::filesystem::path& path, bool prefetch)
    : m_impl(std::make_unique<Impl>(path)) {
    m_impl->start();
    if (prefetch) {
        m_impl->prefetch = true;
        for (std::size_t i = 0; i < prefetch_blocks; ++i) m_impl->spare.push({std::vector<char>(prefetch_block), 0});
        m_impl->worker = std::thread([impl = m_impl.get()] {
            pthread_setname_np(pthread_self(), "davn-read");
            impl->run_worker();
        });
    }
}

ByteStream::~ByteStream() = default;

std::size_t ByteStream::read(char* dst, std::size_t n) {
    if (n == 0) return 0;
    return m_impl->prefetch ? m_impl->consume(dst, n) : m_impl->produce(dst, n);
}

bool ByteStream::gzip() const { return m_impl->gz; }

bool ByteStream::gzip_truncated() const {
    m_impl->wait_done();
    return m_impl->gz_truncated;
}

std::string ByteStream::sha256() const {
    m_impl->wait_done();
    return m_impl->digest;
}

std::uint64_t ByteStream::file_bytes() const {
    m_impl->wait_done();
    return m_impl->bytes;
}

struct ByteQueue::Impl {
    // Blocks of at most block_bytes go round between the two threads.
    std::size_t block_bytes;
    Handover<std::vector<char>> full, spare;
    std::vector<char> current;  // the block being read
    std::size_t cur_pos = 0;
    mutable std::mutex mutex;   // the producer's end and facts
    bool closed = false;
    FileFacts facts;

    Impl(std::size_t blocks, std::size_t capacity)
        : block_bytes(std::max<std::size_t>(1, capacity / blocks)), full(blocks), spare(blocks) {
        for (std::size_t i = 0; i < blocks; ++i) spare.push({});
    }
};

// Blocks of what one read of SUMO's FIFO gives (ingest/fcd_stream), at
// least two of them.
constexpr std::size_t queue_block = std::size_t{1} << 20;

ByteQueue::ByteQueue(std::size_t capacity)
    : m_impl(std::make_unique<Impl>(std::max<std::size_t>(2, capacity / queue_block), capacity)) {}
ByteQueue::~ByteQueue() = default;

void ByteQueue::push(std::string_view bytes) {
    auto& q = *m_impl;
    while (!bytes.empty()) {
        auto block = q.spare.pop();
        if (!block) return;  // the reader gave up
        const auto piece = bytes.substr(0, q.block_bytes);
        block->assign(piece.begin(), piece.end());  // the capacity of an earlier block, reused
        if (!q.full.push(std::move(*block))) return;
        bytes.remove_prefix(piece.size());
    }
}

void ByteQueue::close(FileFacts facts) {
    {
        std::lock_guard lock(m_impl->mutex);
        m_impl->facts = std::move(facts);
        m_impl->closed = true;
    }
    m_impl->full.close();
}

void ByteQueue::abort(std::string why) {
    m_impl->full.fail(std::make_exception_ptr(Error(std::move(why))));  // nothing once closed
}

std::size_t ByteQueue::read(char* dst, std::size_t n) {
    auto& q = *m_impl;
    if (q.cur_pos == q.current.size()) {
        auto block = q.full.pop();
        if (!block) return 0;
        q.spare.push(std::move(q.current));
        q.current = std::move(*block);
        q.cur_pos = 0;
    }
    const std::size_t k = std::min(n, q.current.size() - q.cur_pos);
    std::memcpy(dst, q.current.data() + q.cur_pos, k);
    q.cur_pos += k;
    return k;
}

void ByteQueue::give_up() {
    m_impl->spare.close();
    m_impl->full.stop();
}

bool ByteQueue::gzip() const {
    std::lock_guard lock(m_impl->mutex);
    return m_impl->facts.gzip;
}
bool ByteQueue::gzip_truncated() const { return false; }
std::string ByteQueue::sha256() const {
    std::lock_guard lock(m_impl->mutex);
    return m_impl->facts.sha256;
}
std::uint64_t ByteQueue::file_bytes() const {
    std::lock_guard lock(m_impl->mutex);
    return m_impl->facts.bytes;
}

void advance(Place& p, std::string_view bytes) noexcept {
    for (const char c : bytes) {
        if (c == '\n') {
            ++p.line;
            p.column = 1;
        } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {
            ++p.column;
        }
    }
}

std::string place_in_text(std::string_view name, std::string_view text, std::uint64_t offset) {
    Place p;
    advance(p, text.substr(0, static_cast<std::size_t>(std::min<std::uint64_t>(offset, text.size()))));
    return fmt::format("{}:{}:{}", name, p.line, p.column);
}

Place place_of(const std::filesystem::path& path, std::uint64_t offset) {
    Place p;
    try {
        ByteStream in(path, false);
        std::vector<char> buf(1 << 20);
        std::uint64_t pos = 0;
        while (pos < offset) {
            const auto got = in.read(buf.data(), buf.size());
            if (got == 0) break;
            const auto k = static_cast<std::size_t>(std::min<std::uint64_t>(got, offset - pos));
            advance(p, std::string_view(buf.data(), k));
            pos += got;
        }
    } catch (const std::exception&) {
        // A corrupt tail cannot move an earlier place; keep what was counted.
    }
    return p;
}

std::string where(const std::filesystem::path& path, std::uint64_t offset) {
    const auto p = place_of(path, offset);
    return fmt::format("{}:{}:{}", display_name(path), p.line, p.column);
}

} // namespace davn::ingest
