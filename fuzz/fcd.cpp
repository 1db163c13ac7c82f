// SPDX-License-Identifier: MIT
// libFuzzer target for the FCD chunk parser and the collision reader. Any
// input must either parse into consistent columns or fail with davn::Error.
#include "common/error.hpp"
#include "ingest/collisions.hpp"
#include "ingest/fcd_reader.hpp"

#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

struct Check final : davn::ingest::FcdHandler {
    std::uint64_t records = 0, steps = 0;
    void on_batch(davn::ingest::FcdBatch& b) override {
        std::uint64_t n = 0;
        for (const auto c : b.count) n += c;
        const auto r = b.records();
        if (n != r || b.x.size() != r || b.leader.size() != r || b.lane.size() != r || b.time.size() != b.count.size())
            std::abort();
        for (std::size_t i = 1; i < b.time.size(); ++i)
            if (!(b.time[i] > b.time[i - 1])) std::abort();
        records += r;
        steps += b.steps();
    }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    davn::ingest::FcdOptions o;
    o.chunk_bytes = 4096;  // the smallest buffer: chunk boundaries and growth get exercised
    o.allow_truncated = size > 0 && (data[size - 1] & 1);
    try {
        davn::ingest::FcdReader reader(davn::ingest::FcdReader::Text{text}, o);
        Check check;
        reader.read(check);
        const auto& s = reader.summary();
        if (check.records != s.records || check.steps != s.steps) std::abort();
        if (reader.vehicle_types().size() != reader.vehicle_ids().size()) std::abort();
        for (const auto& id : reader.vehicle_ids())
            if (reader.find_vehicle(id) < 0) std::abort();
    } catch (const davn::Error&) {
    }
    try {
        davn::ingest::parse_collisions(std::string(text), "fuzz.xml");
    } catch (const davn::Error&) {
    }
    return 0;
}
