// SPDX-License-Identifier: MIT
// The damage campaign: flips single bits (seeded) of a small trace and a
// small dataset, over their metadata (the first 8 KiB) and anywhere in the
// file, and runs davn on each damaged copy. Every outcome must be either
// exit 1 with an error naming the file ("refused"), or a result identical
// to the undamaged one ("harmless"). A different result with exit 0
// ("silent") or any other end (a signal, another exit code, a hang:
// "crash") fails the campaign.
//
//   damage_campaign DAVN FIXTURE_RUN WORK_DIR FLIPS SEED
//
// Prints the counts per file and command; exit 1 when any run was silent or
// crashed. CI runs a few hundred flips (ctest); bench/bench-damage many more.
#include "common/files.hpp"
#include "common/process.hpp"
#include "common/random.hpp"

#include <fmt/format.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Outcome {
    int code = -1;  // shell code: 124 for a run that hit its time limit
    std::string out, err;
};

fs::path g_davn, g_work;

Outcome run(const std::vector<std::string>& args) {
    davn::Command c;
    c.program = davn::find_program("timeout");
    c.args = {"-s", "KILL", "60", g_davn.string()};
    c.args.insert(c.args.end(), args.begin(), args.end());
    c.stdout_file = g_work / "out.txt";
    c.stderr_file = g_work / "err.txt";
    Outcome o;
    o.code = davn::Process::start(c).wait().shell_code();
    o.out = davn::read_file(g_work / "out.txt");
    o.err = davn::read_file(g_work / "err.txt");
    return o;
}

// "content_hash HEX" as davn validate prints it.
std::string printed_hash(const std::string& out) {
    const auto at = out.find("content_hash ");
    return at == std::string::npos ? std::string() : out.substr(at + 13, 64);
}

enum class Verdict { refused, harmless, silent, crash };
constexpr std::array<const char*, 4> verdict_names = {"refused", "harmless", "silent", "crash"};

Verdict judge(const Outcome& o, const fs::path& file, bool same_result) {
    if (o.code == 1 && o.err.find("davn: error: ") != std::string::npos &&
        o.err.find(file.filename().string()) != std::string::npos) {
        return Verdict::refused;
    }
    if (o.code == 0) {
        return same_result ? Verdict::harmless : Verdict::silent;
    }
    return Verdict::crash;
}

void flip_bit(const fs::path& from, const fs::path& to, std::uint64_t offset, int bit) {
    auto bytes = davn::read_file(from);
    bytes[offset] = static_cast<char>(static_cast<unsigned char>(bytes[offset]) ^ (1u << bit));
    davn::write_file(to, bytes);
}

} // namespace

int main(int argc, char** argv) try {
    if (argc != 6) {
        std::fprintf(stderr, "usage: damage_campaign DAVN FIXTURE_RUN WORK_DIR FLIPS SEED\n");
        return 2;
    }
    g_davn = fs::absolute(argv[1]);
    const fs::path run_dir = argv[2];
    g_work = argv[3];
    const long flips = std::atol(argv[4]);
    davn::SplitMix64 rng(std::strtoull(argv[5], nullptr, 10));
    fs::create_directories(g_work);
    const auto trace = g_work / "trace.h5", dataset = g_work / "dataset.h5";
    const auto damaged_trace = g_work / "damaged-trace.h5", damaged_dataset = g_work / "damaged-dataset.h5";
    const auto out = g_work / "replayed.h5";

    auto must = [](const Outcome& o, const char* what) {
        if (o.code != 0) {
            throw std::runtime_error(fmt::format("{} failed ({}): {}", what, o.code, o.err));
        }
    };
    must(run({"ingest", run_dir.string(), "-o", trace.string(), "--force"}), "ingest");
    must(run({"replay", trace.string(), "-o", dataset.string(), "--per-vehicle", "-q", "--force"}), "replay");
    const auto trace_hash = printed_hash(run({"validate", trace.string()}).out);
    const auto dataset_hash = printed_hash(run({"validate", dataset.string()}).out);
    const auto dataset_bytes = davn::read_file(dataset);
    const auto trace_size = fs::file_size(trace), dataset_size = fs::file_size(dataset);

    // counts[file and command][verdict]
    std::map<std::string, std::array<long, 4>> counts;
    long bad = 0;
    for (long i = 0; i < flips; ++i) {
        const bool on_trace = i % 2 == 0;
        const auto size = on_trace ? trace_size : dataset_size;
        // Half the flips in the metadata at the start of the file, half anywhere.
        const auto offset = (rng.next() % 2 == 0) ? rng.next() % std::min<std::uint64_t>(size, 8192) : rng.next() % size;
        const int bit = static_cast<int>(rng.next() % 8);
        auto note = [&](const std::string& key, Verdict v, const Outcome& o) {
            ++counts[key][static_cast<std::size_t>(v)];
            if (v == Verdict::silent || v == Verdict::crash) {
                ++bad;
                std::printf("%s: flip %ld at byte %llu bit %d: %s (exit %d)\n%s", key.c_str(), i,
                            static_cast<unsigned long long>(offset), bit, verdict_names[static_cast<std::size_t>(v)],
                            o.code, o.err.c_str());
            }
        };
        if (on_trace) {
            flip_bit(trace, damaged_trace, offset, bit);
            fs::remove(out);
            auto r = run({"replay", damaged_trace.string(), "-o", out.string(), "--per-vehicle", "-q"});
            const bool same = r.code == 0 && davn::read_file(out) == dataset_bytes;
            note("trace, replay", judge(r, damaged_trace, same), r);
            r = run({"validate", damaged_trace.string()});
            note("trace, validate", judge(r, damaged_trace, printed_hash(r.out) == trace_hash), r);
        } else {
            flip_bit(dataset, damaged_dataset, offset, bit);
            const auto r = run({"validate", damaged_dataset.string()});
            note("dataset, validate", judge(r, damaged_dataset, printed_hash(r.out) == dataset_hash), r);
        }
    }
    std::printf("damage campaign: %ld single-bit flips (seed %s) of a %llu-byte trace and a %llu-byte dataset\n",
                flips, argv[5], static_cast<unsigned long long>(trace_size),
                static_cast<unsigned long long>(dataset_size));
    for (const auto& [key, c] : counts) {
        std::printf("  %-18s refused %5ld  harmless %5ld  silent %5ld  crash %5ld\n", key.c_str(), c[0], c[1], c[2],
                    c[3]);
    }
    return bad == 0 ? 0 : 1;
} catch (const std::exception& e) {
    std::fprintf(stderr, "damage_campaign: %s\n", e.what());
    return 1;
}
