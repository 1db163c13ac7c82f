// SPDX-License-Identifier: MIT
// A run's record in the files made from it: the traffic table against the
// layouts' traffic_* attributes.
#include "common/error.hpp"
#include "formats/layout.hpp"
#include "pipeline/traffic.hpp"

#include <catch2/catch.hpp>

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
    const auto record = davn::pipeline::run_record(inputs());
    for (const char* version : {"trace-v1", "trace-v2", "dataset-v1", "dataset-v2"}) {
        INFO(version);
        std::vector<const davn::formats::AttributeSpec*> described;
        for (const auto& a : davn::formats::layout(version).attributes) {
            if (a.name.starts_with(davn::formats::run_attribute_prefix)) described.push_back(&a);
        }
        REQUIRE(described.size() == record.size());
        for (std::size_t i = 0; i < record.size(); ++i) {
            INFO(record[i].name);
            CHECK(described[i]->name == record[i].name);
            CHECK_FALSE(described[i]->required);  // FCD recorded elsewhere has none
            const char* type = std::visit([]<class T>(const T&) { return davn::formats::attribute_type<T>(); },
                                          record[i].value);
            CHECK(described[i]->type == type);
        }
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
