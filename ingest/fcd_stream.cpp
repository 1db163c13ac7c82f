// SPDX-License-Identifier: MIT
#include "ingest/fcd_stream.hpp"

#include "common/error.hpp"
#include "ingest/gzip.hpp"
#include "ingest/source.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <fcntl.h>
#include <pthread.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace davn::ingest {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t read_bytes = std::size_t{1} << 20;
// SUMO writes on while davn compresses a member: a larger pipe lets it.
constexpr int pipe_bytes = 1 << 20;

int open_or_throw(const fs::path& path, int flags) {
    const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
    if (fd < 0) throw Error(fmt::format("cannot open '{}': {}", path.string(), std::strerror(errno)));
    return fd;
}

} // namespace

struct FcdStream::Impl {
    fs::path fifo;
    std::string fifo_name;
    int read_fd = -1;
    // davn's own write end: the reader sees the end of the data only once
    // davn closes it, after SUMO has ended, whether or not SUMO ever opened
    // the FIFO.
    int hold_fd = -1;
    GzipWriter file;
    FcdScanner scanner;
    std::shared_ptr<ByteQueue> parser;
    std::thread reader;
    std::optional<std::string> failure, scan_failure;
    std::uint64_t bytes = 0;

    Impl(const fs::path& f, const fs::path& stored, std::shared_ptr<ByteQueue> q)
        : fifo(f), fifo_name(f.filename().string()), file(stored, fcd_gzip, stored.filename().string()),
          scanner(stored.filename().string()), parser(std::move(q)) {}

    void read_all() {
        try {
            run();
        } catch (const std::exception& e) {
            failure = fmt::format("cannot store SUMO's FCD: {}", e.what());
        }
        // SUMO must not wait on a pipe no one reads: it gets EPIPE instead.
        ::close(read_fd);
        read_fd = -1;
    }

    void run() {
        std::vector<char> buf(read_bytes);
        for (;;) {
            const auto n = ::read(read_fd, buf.data(), buf.size());
            if (n < 0 && errno == EINTR) continue;
            if (n < 0) {
                failure = fmt::format("cannot read SUMO's FCD from '{}': {}", fifo_name, std::strerror(errno));
                return;
            }
            if (n == 0) return;
            const std::string_view text(buf.data(), static_cast<std::size_t>(n));
            bytes += text.size();
            if (!scan_failure) {
                try {
                    scanner.feed(text);
                } catch (const Error& e) {
                    scan_failure = e.what();
                }
            }
            file.write(text);
            if (parser) parser->push(text);
        }
    }
};

FcdStream::FcdStream(const fs::path& fifo, const fs::path& file, std::shared_ptr<ByteQueue> parser)
    : m_impl(std::make_unique<Impl>(fifo, file, std::move(parser))) {
    auto& m = *m_impl;
    if (::mkfifo(m.fifo.c_str(), 0600) != 0)
        throw Error(fmt::format("cannot make the FIFO '{}': {}", m.fifo_name, std::strerror(errno)));
    // Without a writer yet, only a non-blocking open returns; then reads block.
    m.read_fd = open_or_throw(m.fifo, O_RDONLY | O_NONBLOCK);
    try {
        m.hold_fd = open_or_throw(m.fifo, O_WRONLY | O_NONBLOCK);
    } catch (...) {
        ::close(m.read_fd);
        std::error_code ec;
        fs::remove(m.fifo, ec);
        throw;
    }
    ::fcntl(m.read_fd, F_SETFL, ::fcntl(m.read_fd, F_GETFL) & ~O_NONBLOCK);
    ::fcntl(m.read_fd, F_SETPIPE_SZ, pipe_bytes);  // a smaller pipe only costs switches
    m.reader = std::thread([impl = m_impl.get()] {
        pthread_setname_np(pthread_self(), "davn-fcd");
        impl->read_all();
    });
}

FcdStream::~FcdStream() {
    auto& m = *m_impl;
    if (m.parser) m.parser->abort("the run ended before its FCD did");  // nothing after finish()
    if (m.hold_fd >= 0) ::close(m.hold_fd);
    if (m.reader.joinable()) m.reader.join();
    if (m.read_fd >= 0) ::close(m.read_fd);
    std::error_code ec;
    fs::remove(m.fifo, ec);
}

FcdStream::Result FcdStream::finish() {
    auto& m = *m_impl;
    ::close(m.hold_fd);
    m.hold_fd = -1;
    m.reader.join();
    Result r;
    r.failure = m.failure ? m.failure : m.scan_failure;
    try {
        m.file.finish();
        r.sha256 = m.file.sha256();
    } catch (const Error& e) {
        if (!r.failure) r.failure = e.what();
    }
    r.scan = m.scanner.finish();
    r.xml_bytes = m.bytes;
    if (!r.failure && m.bytes == 0) r.failure = "sumo wrote no FCD";
    if (m.parser) {
        if (r.failure) m.parser->abort(*r.failure);
        else m.parser->close({true, m.file.sha256(), m.file.file_bytes()});
    }
    std::error_code ec;
    fs::remove(m.fifo, ec);
    return r;
}

} // namespace davn::ingest
