// SPDX-License-Identifier: MIT
// A run's record in the files made from it: the traffic table against the
// layouts' traffic_* attributes.
#include "common/error.hpp"
#include "formats/layout.hpp"
#include "pipeline/traffic.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string_view>

#include <variant>

namespace {

davn::traffic::RunInputs inputs() {
    davn::traffic::RunInputs in;
    in.parameters.density_veh_per_km = 75;
    in.parameters.seed = 4;
    in.sumo_version = "Eclipse SUMO sumo Version 1.15.0";
    in.scenario_sha256 = std::string(64, 'a');
    return in;
}

} // namespace

TEST_CASE("every layout describes the run record the traffic table makes", "[pipeline][traffic][layout]") {
    for (const char* version : {"trace-v1", "trace-v2", "dataset-v1", "dataset-v2"}) {
        INFO(version);
        // The released v1 layouts know runs by density of the ring alone,
        // without the scenario's name and replay defaults.
        const bool v1 = std::string_view(version).ends_with("-v1");
        const auto& attributes = davn::formats::layout(version).attributes;
        for (const auto demand : {davn::traffic::Demand::density, davn::traffic::Demand::scale,
                                  davn::traffic::Demand::rate}) {
            if (v1 && demand != davn::traffic::Demand::density) continue;
            auto in = inputs();
            in.parameters.demand = demand;
            auto record = davn::pipeline::run_record(in);
            if (v1) std::erase_if(record, [](const auto& a) { return a.name.starts_with("traffic_scenario_") &&
                                                                      !a.name.ends_with("sha256"); });
            std::size_t at = 0;  // in the layout's order
            for (const auto& a : record) {
                INFO(a.name);
                const auto it = std::find_if(attributes.begin() + static_cast<std::ptrdiff_t>(at), attributes.end(),
                                             [&](const auto& d) { return d.name == a.name; });
                REQUIRE(it != attributes.end());
                at = static_cast<std::size_t>(it - attributes.begin()) + 1;
                CHECK_FALSE(it->required);  // FCD recorded elsewhere has none
                const char* type =
                    std::visit([]<class T>(const T&) { return davn::formats::attribute_type<T>(); }, a.value);
                CHECK(it->type == type);
            }
        }
        // And nothing described that no run record has.
        std::size_t traffic = 0;
        for (const auto& d : attributes) traffic += d.name.starts_with(davn::formats::run_attribute_prefix) ? 1 : 0;
        CHECK(traffic == (v1 ? 8u : 12u));
    }
}

TEST_CASE("a run record reads back to the run's inputs, or names what it lacks", "[pipeline][traffic]") {
    const auto in = inputs();
    auto record = davn::pipeline::run_record(in);
    const auto back = davn::pipeline::run_inputs(record, "t.h5");
    REQUIRE(back.has_value());
    CHECK(davn::traffic::job_key(*back) == davn::traffic::job_key(in));
    CHECK_FALSE(davn::pipeline::run_inputs({}, "t.h5").has_value());
    record.erase(record.begin() + 2);  // traffic_duration_ms
    CHECK_THROWS_WITH(davn::pipeline::run_inputs(record, "t.h5"),
                      "cannot read the traffic run of 't.h5': it has no attribute traffic_duration_ms of the type "
                      "this davn reads");
}
