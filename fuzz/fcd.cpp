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
    double sum = 0.0;  // of the numbers, NaN as 0: a digest of the columns' values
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
        for (const auto* col : {&b.x, &b.y, &b.speed, &b.angle, &b.pos, &b.acceleration, &b.leader_gap, &b.leader_speed})
            for (const double v : *col) sum += v == v ? v : 0.0;
        for (std::size_t i = 0; i < r; ++i) sum += b.vehicle[i] + 3.0 * b.leader[i] + 7.0 * b.lane[i];
    }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    davn::ingest::FcdOptions o;
    o.chunk_bytes = 4096;  // the smallest buffer: chunk boundaries and growth get exercised
    o.allow_truncated = size > 0 && (data[size - 1] & 1);
    // The scan of SUMO's layout and pugixml's DOM must agree on every input:
    // the same records or the same message.
    std::string outcome[2];
    for (const bool dom : {false, true}) {
        o.dom = dom;
        try {
            davn::ingest::FcdReader reader(davn::ingest::FcdReader::Text{text}, o);
            Check check;
            reader.read(check);
            const auto& s = reader.summary();
            if (check.records != s.records || check.steps != s.steps) std::abort();
            if (reader.vehicle_types().size() != reader.vehicle_ids().size()) std::abort();
            for (const auto& id : reader.vehicle_ids())
                if (reader.find_vehicle(id) < 0) std::abort();
            outcome[dom] = std::to_string(check.records) + " records " + std::to_string(check.sum) + " " +
                           std::to_string(reader.vehicle_ids().size()) + " vehicles " +
                           std::to_string(reader.lane_ids().size()) + " lanes " +
                           std::to_string(s.present) + " " + std::to_string(s.ignored_attributes.size()) +
                           std::to_string(s.ignored_elements.size());
        } catch (const davn::Error& e) {
            outcome[dom] = e.what();
        }
    }
    if (outcome[0] != outcome[1]) std::abort();
    try {
        davn::ingest::parse_collisions(std::string(text), "fuzz.xml");
    } catch (const davn::Error&) {
    }
    return 0;
}
