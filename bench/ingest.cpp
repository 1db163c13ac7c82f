// SPDX-License-Identifier: MIT
// Figures for bench/bench-ingest:
//   bench_ingest parse FCD [CHUNK_KB]               FCD reader alone (null handler)
//   bench_ingest stages FCD.xml OUT THREADS         each stage of ingest on its own: read+hash,
//                                                   parse (from the mapped file), write (of batches
//                                                   held in memory)
//   bench_ingest ingest FCD OUT GZIP SHUFFLE CHUNK  whole ingest with a given record storage
//   bench_ingest readback TRACE [STEPS]             the replay's 8 columns, in blocks of STEPS
//   bench_ingest compress FCD.xml                   the gzip compressors on one core: MB/s and size
#include "ingest/fcd_reader.hpp"
#include "ingest/gzip.hpp"
#include "formats/trace.hpp"
#include "pipeline/ingest.hpp"
#include "pipeline/replay.hpp"

#include "common/sha256.hpp"
#include "ingest/source.hpp"

#include <chrono>
#include <deque>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <fstream>
#include <isa-l/igzip_lib.h>
#include <iterator>
#include <libdeflate.h>
#include <vector>
#include <zlib.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Null final : davn::ingest::FcdHandler {
    std::uint64_t records = 0;
    void on_batch(davn::ingest::FcdBatch& b) override { records += b.records(); }
};

// Keeps every batch (the write stage's input).
struct Keep final : davn::ingest::FcdHandler {
    std::deque<davn::ingest::FcdBatch> batches;
    void on_batch(davn::ingest::FcdBatch& b) override { std::swap(batches.emplace_back(), b); }
};

// The file's bytes mapped from the page cache: no copy, nothing allocated.
struct Mapped {
    explicit Mapped(const char* path) {
        const int fd = ::open(path, O_RDONLY);
        struct stat st {};
        if (fd < 0 || ::fstat(fd, &st) != 0) throw std::runtime_error(std::string("cannot open ") + path);
        size = static_cast<std::size_t>(st.st_size);
        data = static_cast<const char*>(::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0));
        ::close(fd);
        if (data == MAP_FAILED) throw std::runtime_error(std::string("cannot map ") + path);
    }
    ~Mapped() { ::munmap(const_cast<char*>(data), size); }
    const char* data = nullptr;
    std::size_t size = 0;
};

// One line per stage: MB/s of XML by wall time, and the whole for scale.
void stages(const char* fcd, const char* out, unsigned threads) {
    const double mb = static_cast<double>(std::filesystem::file_size(fcd)) / 1e6;
    {
        // Read and hash as ingest does it: on the prefetch thread, handed over in blocks.
        const auto t0 = std::chrono::steady_clock::now();
        davn::ingest::ByteStream in(fcd);
        std::vector<char> buf(512 << 10);
        while (in.read(buf.data(), buf.size()) > 0) {
        }
        const auto digest = in.sha256();
        const double s = seconds_since(t0);
        std::printf("stage read+hash: %.3f s = %.0f MB/s (sha256 %s)\n", s, mb / s, digest.substr(0, 16).c_str());
    }
    const Mapped map(fcd);
    for (unsigned t : {1u, threads}) {
        davn::ingest::FcdOptions o;
        o.threads = t;
        const auto t0 = std::chrono::steady_clock::now();
        davn::ingest::FcdReader r(davn::ingest::FcdReader::Text{{map.data, map.size}}, o);
        Null h;
        r.read(h);
        const double s = seconds_since(t0);
        std::printf("stage parse, %u thread%s: %.3f s = %.0f MB/s\n", t, t == 1 ? "" : "s", s, mb / s);
        if (t == threads) break;
    }
    davn::ingest::FcdOptions o;
    o.threads = threads;
    davn::ingest::FcdReader r(davn::ingest::FcdReader::Text{{map.data, map.size}}, o);
    Keep keep;
    r.read(keep);
    const auto t0 = std::chrono::steady_clock::now();
    {
        davn::formats::TraceWriter w(out);
        for (auto& b : keep.batches) w.on_batch(b);
        w.finish(r, {});
    }
    const double s = seconds_since(t0);
    std::printf("stage write: %.3f s = %.0f MB/s of XML (%.1f MB of trace, no fsync)\n", s, mb / s,
                static_cast<double>(std::filesystem::file_size(out)) / 1e6);
}

std::string slurp(const char* path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void report(const char* what, int level, std::size_t in, std::size_t out, double s) {
    std::printf("compress %-10s level %d: %6.1f MB/s, %6.2f MB (%.3f of the input)\n", what, level,
                static_cast<double>(in) / 1e6 / s, static_cast<double>(out) / 1e6,
                static_cast<double>(out) / static_cast<double>(in));
}

// libdeflate in members of the writer's size; ISA-L and zlib as one stream.
void compressors(const std::string& xml) {
    const std::size_t member = davn::ingest::fcd_gzip.member_bytes;
    for (int level : {1, 3, 4, 5, 6}) {
        auto* c = libdeflate_alloc_compressor(level);
        std::vector<char> out(libdeflate_gzip_compress_bound(c, member));
        const auto t0 = std::chrono::steady_clock::now();
        std::size_t total = 0;
        for (std::size_t at = 0; at < xml.size(); at += member)
            total += libdeflate_gzip_compress(c, xml.data() + at, std::min(member, xml.size() - at), out.data(),
                                              out.size());
        report("libdeflate", level, xml.size(), total, seconds_since(t0));
        libdeflate_free_compressor(c);
    }
    const std::uint32_t lvl_buf[] = {ISAL_DEF_LVL0_DEFAULT, ISAL_DEF_LVL1_DEFAULT, ISAL_DEF_LVL2_DEFAULT,
                                     ISAL_DEF_LVL3_DEFAULT};
    for (int level : {1, 2, 3}) {
        std::vector<std::uint8_t> lb(lvl_buf[level]), out(1 << 20);
        isal_zstream z;
        isal_deflate_init(&z);
        z.level = static_cast<std::uint32_t>(level);
        z.level_buf = lb.data();
        z.level_buf_size = static_cast<std::uint32_t>(lb.size());
        z.gzip_flag = IGZIP_GZIP;
        z.end_of_stream = 1;
        z.next_in = reinterpret_cast<std::uint8_t*>(const_cast<char*>(xml.data()));
        z.avail_in = static_cast<std::uint32_t>(xml.size());
        const auto t0 = std::chrono::steady_clock::now();
        std::size_t total = 0;
        do {
            z.next_out = out.data();
            z.avail_out = static_cast<std::uint32_t>(out.size());
            isal_deflate(&z);
            total += out.size() - z.avail_out;
        } while (z.internal_state.state != ZSTATE_END);
        report("isa-l", level, xml.size(), total, seconds_since(t0));
    }
    for (int level : {1, 6}) {
        z_stream z{};
        deflateInit2(&z, level, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
        std::vector<unsigned char> out(1 << 20);
        z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(xml.data()));
        z.avail_in = static_cast<uInt>(xml.size());
        const auto t0 = std::chrono::steady_clock::now();
        std::size_t total = 0;
        int rc = Z_OK;
        do {
            z.next_out = out.data();
            z.avail_out = static_cast<uInt>(out.size());
            rc = deflate(&z, Z_FINISH);
            total += out.size() - z.avail_out;
        } while (rc != Z_STREAM_END);
        deflateEnd(&z);
        report("zlib", level, xml.size(), total, seconds_since(t0));
    }
}

} // namespace

int main(int argc, char** argv) try {
    const std::string mode = argc > 1 ? argv[1] : "";
    const auto t0 = std::chrono::steady_clock::now();
    if (mode == "parse" && (argc == 3 || argc == 4)) {
        davn::ingest::FcdOptions o;
        if (argc == 4) o.chunk_bytes = std::strtoull(argv[3], nullptr, 10) << 10;
        davn::ingest::FcdReader r(argv[2], o);
        Null h;
        r.read(h);
        const double s = seconds_since(t0);
        const auto& sum = r.summary();
        std::printf("parse: %llu records, %.1f MB XML in %.3f s: %.0f MB/s, %.2f M records/s\n",
                    static_cast<unsigned long long>(h.records), static_cast<double>(sum.xml_bytes) / 1e6, s,
                    static_cast<double>(sum.xml_bytes) / 1e6 / s, static_cast<double>(h.records) / 1e6 / s);
    } else if (mode == "ingest" && argc == 7) {
        davn::pipeline::IngestOptions o;
        o.fcd = argv[2];
        o.output = argv[3];
        o.force = true;
        o.storage.gzip_level = std::atoi(argv[4]);
        o.storage.shuffle = std::atoi(argv[5]) != 0;
        o.storage.chunk = std::strtoull(argv[6], nullptr, 10);
        const auto r = davn::pipeline::ingest_trace(o);
        std::printf("ingest gzip=%s shuffle=%s chunk=%s: %.3f s, %.0f MB/s, trace %.1f MB\n", argv[4], argv[5],
                    argv[6], r.seconds, static_cast<double>(r.summary.xml_bytes) / 1e6 / r.seconds,
                    static_cast<double>(std::filesystem::file_size(o.output)) / 1e6);
    } else if (mode == "stages" && argc == 5) {
        stages(argv[2], argv[3], static_cast<unsigned>(std::atoi(argv[4])));
    } else if (mode == "compress" && argc == 3) {
        compressors(slurp(argv[2]));
    } else if (mode == "readback" && argc >= 3) {
        const std::uint64_t block = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 256;
        davn::formats::TraceReader r(argv[2]);
        davn::formats::TraceRecords rec;
        const auto columns = davn::pipeline::replay_columns(true);
        std::uint64_t n = 0;
        double check = 0.0;
        for (std::uint64_t s = 0; s < r.step_count(); s += block) {
            r.read_steps(s, std::min(block, r.step_count() - s), rec, columns);
            n += rec.records();
            if (!rec.x.empty()) check += rec.x.front();
        }
        const double s = seconds_since(t0);
        std::printf("readback: %llu records x 8 columns in blocks of %llu steps: %.3f s (%.0f M records/s; check %g)\n",
                    static_cast<unsigned long long>(n), static_cast<unsigned long long>(block), s,
                    static_cast<double>(n) / 1e6 / s, check);
    } else {
        std::fprintf(stderr, "usage: bench_ingest parse FCD [CHUNK_KB] | stages FCD.xml OUT THREADS | ingest FCD OUT GZIP SHUFFLE CHUNK | readback TRACE [STEPS]\n");
        return 2;
    }
    return 0;
} catch (const std::exception& e) {
    std::fprintf(stderr, "bench_ingest: %s\n", e.what());
    return 1;
}
