// SPDX-License-Identifier: MIT
#pragma once

// The per-record columns of floating car data: one entry per vehicle and
// timestep, as the FCD reader hands them out and a trace stores them
// (/records/NAME in schemas/trace-v1.json).
//
// This is the one table of them. Adding a column is a member here and a
// line in for_each_record_column (then the JSON description, its page, and
// the FCD attribute that fills it in the reader); every reader and writer
// of traces follows from the table.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace davn::ingest {

template <template <class> class Slot> struct RecordColumnsOf {
    Slot<std::int32_t> vehicle;  // index into the vehicle ids
    Slot<double> x, y;           // m, front bumper centre
    Slot<double> speed;          // m/s
    Slot<double> angle;          // degree, NaN when absent
    Slot<double> pos;            // m along the lane, NaN when absent
    Slot<double> acceleration;   // m/s^2, NaN when absent
    Slot<std::int32_t> lane;     // index into the lane ids, -1 when absent
    Slot<std::int32_t> leader;   // vehicle index, -1 for no leader
    Slot<double> leader_gap;     // m, NaN for no leader
    Slot<double> leader_speed;   // m/s, NaN for no leader
};

// Calls f(name, c.member...) for every column, in the layout's order, with
// the same member of each argument: for_each_record_column(f, a, b) pairs
// a.x with b.x.
template <class F, class... C> constexpr void for_each_record_column(F&& f, C&&... c) {
    f("vehicle", c.vehicle...);
    f("x", c.x...);
    f("y", c.y...);
    f("speed", c.speed...);
    f("angle", c.angle...);
    f("pos", c.pos...);
    f("acceleration", c.acceleration...);
    f("lane", c.lane...);
    f("leader", c.leader...);
    f("leader_gap", c.leader_gap...);
    f("leader_speed", c.leader_speed...);
}

template <class T> using Values = std::vector<T>;
template <class T> using Wanted = bool;

// The columns' values; empty columns are those not read.
struct RecordColumns : RecordColumnsOf<Values> {
    std::size_t records() const noexcept { return vehicle.size(); }
    void clear() noexcept {
        for_each_record_column([](const char*, auto& v) { v.clear(); }, *this);
    }
};

// Which columns to read.
using RecordSelection = RecordColumnsOf<Wanted>;
constexpr RecordSelection all_record_columns() {
    RecordSelection s{};
    for_each_record_column([](const char*, bool& w) { w = true; }, s);
    return s;
}

} // namespace davn::ingest
