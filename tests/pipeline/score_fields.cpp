// SPDX-License-Identifier: MIT
// The table of score keys (pipeline/score_fields.hpp), which a release's
// croissant.json describes the scores by, against what score_row writes.
#include "pipeline/score.hpp"
#include "pipeline/score_fields.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <set>
#include <string>

using davn::pipeline::ScoreKind;

namespace {

// Rows with every value set, and of runs of each demand kind and of none,
// so that a key written only for some of them is seen.
std::vector<nlohmann::json> rows() {
    std::vector<nlohmann::json> out;
    for (const auto demand : {davn::traffic::Demand::density, davn::traffic::Demand::scale, davn::traffic::Demand::rate}) {
        davn::pipeline::Score s;
        s.dataset = "d.h5";
        s.trajectory_source = "policy report";
        s.trace_content_hash = std::string(64, 'a');
        davn::traffic::RunInputs in;
        in.parameters.demand = demand;
        s.traffic = in;
        s.steps = 10;
        s.uavs = 4;
        s.duration_s = 4.0;
        s.idle_uavs = {2};
        s.trace = "d010-s1";
        s.split = "test";
        out.push_back(davn::pipeline::score_row(s));
    }
    out.push_back(davn::pipeline::score_row(davn::pipeline::Score{}));
    return out;
}

bool kind_fits(ScoreKind kind, const nlohmann::json& v) {
    switch (kind) {
    case ScoreKind::text: return v.is_string();
    case ScoreKind::integer: return v.is_number_integer();
    case ScoreKind::number: return v.is_number() || v.is_null();
    case ScoreKind::integers: return v.is_array();
    case ScoreKind::parameters: return v.is_object() || v.is_null();
    case ScoreKind::object: return v.is_object();
    }
    return false;
}

} // namespace

TEST_CASE("score_fields has a row for every key score_row writes, and no other (croissant.json)", "[pipeline][score]") {
    std::set<std::string> written, described;
    for (const auto& row : rows()) {
        for (const auto& [k, v] : row.items()) written.insert(k);
    }
    for (const auto& f : davn::pipeline::score_fields()) {
        INFO(f.key);
        CHECK(described.insert(std::string(f.key)).second);  // once
        CHECK_FALSE(f.meaning.empty());
    }
    for (const auto& k : written) {
        INFO("score_row writes '" << k << "': give it a row in pipeline/score_fields.hpp");
        CHECK(described.contains(k));
    }
    for (const auto& k : described) {
        INFO("pipeline/score_fields.hpp describes '" << k << "', which score_row does not write");
        CHECK(written.contains(k));
    }
}

TEST_CASE("each score field's kind is that of the value score_row writes", "[pipeline][score]") {
    for (const auto& row : rows()) {
        for (const auto& f : davn::pipeline::score_fields()) {
            const auto key = std::string(f.key);
            if (!row.contains(key)) continue;  // the case above names it
            INFO(key << " = " << row.at(key).dump());
            // A trace's name and a split are null where no sweep gives them.
            const bool may_be_null = key == "trace" || key == "split";
            CHECK((kind_fits(f.kind, row.at(key)) || (may_be_null && row.at(key).is_null())));
        }
    }
}
