// SPDX-License-Identifier: MIT
// Runs the fuzz target without libFuzzer (for CI with any compiler): every
// file of a corpus folder, then N deterministic mutations of them.
//   fuzz_fcd_replay CORPUS_DIR N SEED
#include "common/random.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

struct SplitMix {
    davn::SplitMix64 g;
    explicit SplitMix(std::uint64_t seed) : g(seed) {}
    std::uint64_t next() { return g.next(); }
    std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
};

const char* const tokens[] = {"<timestep time=\"", "</timestep>", "<timestep time=\"1\"/>", "<vehicle id=\"",
                              "\" x=\"", "leaderID=\"\"", "leaderGap=\"-1\"", "/>", "</fcd-export>", "<fcd-export>",
                              "&amp;", "&#x41;", "<!--", "-->", "nan", "-0.00", "1e308", "@", "\"", "<", ">",
                              "\n", "<![CDATA[", "]]>", "<?xml version=\"1.0\"?>", "<collision time=\"1\" "};

void run(const std::string& s) {
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: %s CORPUS_DIR N SEED\n", argv[0]);
        return 2;
    }
    std::vector<std::string> corpus;
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(argv[1])) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
        std::ifstream in(f, std::ios::binary);
        corpus.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        run(corpus.back());
    }
    if (corpus.empty()) return 1;
    const auto n = std::strtoull(argv[2], nullptr, 10);
    SplitMix rng{std::strtoull(argv[3], nullptr, 10)};
    for (std::uint64_t i = 0; i < n; ++i) {
        std::string s = corpus[rng.below(corpus.size())];
        const auto edits = 1 + rng.below(4);
        for (std::size_t k = 0; k < edits; ++k) {
            const auto at = rng.below(s.size() + 1);
            switch (rng.below(6)) {
            case 0:  // flip a byte
                if (!s.empty()) s[std::min(at, s.size() - 1)] ^= static_cast<char>(1 + rng.below(255));
                break;
            case 1:  // cut the end
                s.resize(at);
                break;
            case 2:  // delete a range
                s.erase(at, rng.below(64));
                break;
            case 3:  // insert a token
                s.insert(at, tokens[rng.below(std::size(tokens))]);
                break;
            case 4: {  // duplicate a range
                const auto len = rng.below(256);
                s.insert(at, s.substr(rng.below(s.size() + 1), len));
                break;
            }
            default:  // splice in another corpus entry
                s.insert(at, corpus[rng.below(corpus.size())].substr(0, rng.below(512)));
                break;
            }
        }
        run(s);
    }
    std::printf("ran %zu corpus files and %llu mutations\n", corpus.size(), static_cast<unsigned long long>(n));
    return 0;
}
