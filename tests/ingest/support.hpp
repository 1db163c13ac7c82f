// SPDX-License-Identifier: MIT
#pragma once

#include "common/random.hpp"

#include "ingest/fcd_reader.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace davn::test {

// Gathers every batch into one set of columns.
struct CollectAll final : ingest::FcdHandler {
    ingest::FcdBatch all;
    std::size_t batches = 0;
    void on_batch(ingest::FcdBatch& b) override {
        ++batches;
        auto cat = [](auto& dst, const auto& src) { dst.insert(dst.end(), src.begin(), src.end()); };
        cat(all.time, b.time);
        cat(all.count, b.count);
        cat(all.vehicle, b.vehicle);
        cat(all.lane, b.lane);
        cat(all.leader, b.leader);
        cat(all.x, b.x);
        cat(all.y, b.y);
        cat(all.speed, b.speed);
        cat(all.angle, b.angle);
        cat(all.pos, b.pos);
        cat(all.acceleration, b.acceleration);
        cat(all.leader_gap, b.leader_gap);
        cat(all.leader_speed, b.leader_speed);
    }
};

// Tests draw their own numbers from davn's SplitMix64 (no std:: distributions).
struct SplitMix {
    davn::SplitMix64 g;
    explicit SplitMix(std::uint64_t seed) : g(seed) {}
    std::uint64_t next() { return g.next(); }
    std::uint64_t below(std::uint64_t n) { return next() % n; }
};

} // namespace davn::test
