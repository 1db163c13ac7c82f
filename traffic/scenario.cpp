// SPDX-License-Identifier: MIT
#include "traffic/scenario.hpp"

#include "common/data.hpp"
#include "common/error.hpp"
#include "common/sha256.hpp"
#include "traffic/run.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace davn::traffic {

namespace fs = std::filesystem;

const std::vector<std::string>& netconvert_options() {
    // The coordinates stay in the report's frame; no internal junction links
    // avoids SUMO 1.15's lane-change assertion on rings.
    static const std::vector<std::string> options = {
        "--node-files",      "scenario/ring.nod.xml",
        "--edge-files",      "scenario/ring.edg.xml",
        "--offset.disable-normalization", "true",
        "--no-internal-links", "true",
        "--no-turnarounds",  "true",
        "--output-file",     "ring.net.xml",
    };
    return options;
}

fs::path default_scenario_dir() { return data_dir() / "scenarios/ring"; }

std::string scenario_hash(const fs::path& scenario_dir) {
    Sha256 h;
    h.update(std::string_view("davn ring scenario\n"));
    for (const char* name : scenario_files) {
        const fs::path p = scenario_dir / name;
        std::error_code ec;
        if (!fs::is_regular_file(p, ec)) {
            throw Error(fmt::format("cannot find scenario file '{}'", p.string()));
        }
        h.update(fmt::format("{} {}\n", name, sha256_file(p)));
    }
    h.update(std::string_view("netconvert"));
    for (const auto& a : netconvert_options()) {
        h.update(fmt::format(" {}", a));
    }
    h.update(std::string_view("\n"));
    return h.hex_digest();
}

std::vector<RingEdge> ring_from_lanes(const std::vector<NetLane>& lanes, const fs::path& net) {
    std::vector<RingEdge> ring;
    for (const char* id : ring_edge_ids) {
        const auto lane = fmt::format("{}_0", id);
        const auto it = std::find_if(lanes.begin(), lanes.end(), [&](const auto& l) { return l.id == lane; });
        if (it == lanes.end()) {
            throw Error(fmt::format("cannot find the length of lane '{}' in '{}'", lane, net.string()));
        }
        ring.push_back({id, it->length_m});
    }
    return ring;
}

} // namespace davn::traffic
