// SPDX-License-Identifier: MIT
// Figures for bench/bench-ingest:
//   bench_ingest parse FCD [CHUNK_KB]               FCD reader alone (null handler)
//   bench_ingest ingest FCD OUT GZIP SHUFFLE CHUNK  whole ingest with a given record storage
//   bench_ingest readback TRACE [STEPS]             the replay's 8 columns, in blocks of STEPS
#include "ingest/fcd_reader.hpp"
#include "formats/trace.hpp"
#include "pipeline/ingest.hpp"
#include "pipeline/replay.hpp"

#include <chrono>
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
        std::fprintf(stderr, "usage: bench_ingest parse FCD [CHUNK_KB] | ingest FCD OUT GZIP SHUFFLE CHUNK | readback TRACE [STEPS]\n");
        return 2;
    }
    return 0;
} catch (const std::exception& e) {
    std::fprintf(stderr, "bench_ingest: %s\n", e.what());
    return 1;
}
