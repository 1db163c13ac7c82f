// SPDX-License-Identifier: MIT
#include "ingest/gzip.hpp"

#include "common/error.hpp"
#include "common/handover.hpp"
#include "common/sha256.hpp"

#include <fmt/format.h>
#include <libdeflate.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <mutex>
#include <pthread.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace davn::ingest {

std::string gzip_library() { return "libdeflate " LIBDEFLATE_VERSION_STRING; }

struct GzipWriter::Impl {
    std::filesystem::path path;
    std::string name;  // in messages
    GzipSettings settings;
    int fd = -1;
    libdeflate_compressor* compressor = nullptr;
    Sha256 sha;
    std::string digest;
    std::uint64_t written = 0, input = 0;

    // The caller fills one member's input while the worker compresses the
    // other; the two buffers go round between them.
    struct Member {
        std::vector<char> data;
        std::size_t len = 0;
    };
    Member filling;
    std::vector<char> out;
    Handover<Member> full{2}, spare{2};
    std::mutex error_mutex;
    std::string error;  // the first failure; later input is dropped
    std::thread worker;

    void fail(std::string why) {
        std::lock_guard lock(error_mutex);
        if (error.empty()) error = std::move(why);
    }
    bool failed() {
        std::lock_guard lock(error_mutex);
        return !error.empty();
    }

    // One member: compressed whole, written, hashed (on the worker).
    void member(const char* data, std::size_t n) {
        const auto size = libdeflate_gzip_compress(compressor, data, n, out.data(), out.size());
        if (size == 0) return fail(fmt::format("cannot compress into '{}'", name));
        for (std::size_t done = 0; done < size;) {
            const auto k = ::write(fd, out.data() + done, size - done);
            if (k < 0 && errno == EINTR) continue;
            if (k < 0) return fail(fmt::format("cannot write '{}': {}", name, std::strerror(errno)));
            done += static_cast<std::size_t>(k);
        }
        sha.update(std::span(reinterpret_cast<const std::byte*>(out.data()), size));
        written += size;
    }

    void run() {
        while (auto m = full.pop()) {
            if (!failed()) member(m->data.data(), m->len);
            m->len = 0;
            spare.push(std::move(*m));
        }
    }

    void hand_over() {
        full.push(std::move(filling));
        filling = *spare.pop();
    }

    void stop() {
        if (!worker.joinable()) return;
        full.close();
        worker.join();
    }
};

GzipWriter::GzipWriter(std::filesystem::path path, GzipSettings settings, std::string name)
    : m_impl(std::make_unique<Impl>()) {
    auto& m = *m_impl;
    m.path = std::move(path);
    m.name = name.empty() ? m.path.string() : std::move(name);
    m.settings = settings;
    m.fd = ::open(m.path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (m.fd < 0) throw Error(fmt::format("cannot create '{}': {}", m.name, std::strerror(errno)));
    m.compressor = libdeflate_alloc_compressor(settings.level);
    if (m.compressor == nullptr) {
        ::close(m.fd);
        throw Error(fmt::format("cannot start gzip compression at level {}", settings.level));
    }
    // Allocated once: first touches of fresh memory are slow.
    m.filling.data.resize(settings.member_bytes);
    m.spare.push({std::vector<char>(settings.member_bytes), 0});
    m.out.resize(libdeflate_gzip_compress_bound(m.compressor, settings.member_bytes));
    m.worker = std::thread([impl = m_impl.get()] {
        pthread_setname_np(pthread_self(), "davn-gzip");
        impl->run();
    });
}

GzipWriter::~GzipWriter() {
    m_impl->stop();
    if (m_impl->fd >= 0) ::close(m_impl->fd);
    libdeflate_free_compressor(m_impl->compressor);
}

void GzipWriter::write(std::string_view bytes) {
    auto& m = *m_impl;
    m.input += bytes.size();
    while (!bytes.empty()) {
        auto& f = m.filling;
        const auto k = std::min(bytes.size(), f.data.size() - f.len);
        std::memcpy(f.data.data() + f.len, bytes.data(), k);
        f.len += k;
        bytes.remove_prefix(k);
        if (f.len == f.data.size()) m.hand_over();
    }
}

void GzipWriter::finish() {
    auto& m = *m_impl;
    // Empty input still makes a valid gzip file: one empty member.
    if (m.filling.len > 0 || m.input == 0) m.hand_over();
    m.stop();
    if (::close(m.fd) != 0) m.fail(fmt::format("cannot write '{}': {}", m.name, std::strerror(errno)));
    m.fd = -1;
    if (!m.error.empty()) throw Error(m.error);
    m.digest = m.sha.hex_digest();
}

std::string GzipWriter::sha256() const { return m_impl->digest; }
std::uint64_t GzipWriter::file_bytes() const noexcept { return m_impl->written; }
std::uint64_t GzipWriter::input_bytes() const noexcept { return m_impl->input; }

} // namespace davn::ingest
