// SPDX-License-Identifier: MIT
// The one table of traffic parameters: texts, flags, JSON and the job key.
#include "common/error.hpp"
#include "traffic/parameters.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <set>

using namespace davn::traffic;

namespace {

// The report's run at 25 veh/km, seed 1 (data/configs/default-sweep.toml).
Parameters report_run() {
    Parameters p;
    p.density_veh_per_km = 25;
    p.seed = 1;
    return p;
}

} // namespace

TEST_CASE("every parameter has its own name in every place", "[traffic][parameters]") {
    const auto infos = parameter_infos();
    REQUIRE(infos.size() == 8);
    for (auto field : {&ParameterInfo::name, &ParameterInfo::sweep_key, &ParameterInfo::json_key,
                       &ParameterInfo::index_key, &ParameterInfo::label}) {
        std::set<std::string_view> seen;
        for (const auto& p : infos) {
            CHECK_FALSE((p.*field).empty());
            CHECK(seen.insert(p.*field).second);
        }
    }
    // The index's keys sit beside the replay's: none may be a config key.
    for (const auto& p : infos) CHECK(p.index_key != "seed");
    CHECK(find_parameter_by_sweep_key("densities") == &parameter::density);
    CHECK(find_parameter_by_sweep_key("density") == nullptr);
    // Each demand kind has one parameter of its own for its amount.
    for (const auto d : {Demand::density, Demand::scale, Demand::rate}) {
        int own = 0;
        for (const auto& p : infos) own += p.demands == static_cast<unsigned>(d) ? 1 : 0;
        CHECK(own == 1);
        CHECK(demand_parameter(d).demands == static_cast<unsigned>(d));
    }
}

TEST_CASE("a run of a demand kind takes the parameters of that kind only", "[traffic][parameters]") {
    Parameters p;
    p.demand = Demand::scale;
    p.scale = 2.5;
    p.seed = 7;
    p.duration_ms = 60'000;
    // No density, rate or shares: a scenario's own routes bring their vehicles.
    CHECK(command_args(p) == std::vector<std::string>{"--scale", "2.5", "--seed", "7", "--duration", "60",
                                                      "--warmup", "0"});
    const auto j = parameters_json(p);
    CHECK(j == nlohmann::json::parse(R"({"scale": 2.5, "seed": 7, "duration_ms": 60000, "warmup_ms": 0})"));
    const auto back = parameters_from_json(j);
    CHECK(back.demand == Demand::scale);
    CHECK(parameters_json(back) == j);
    // A density of 0 does not matter to a run by scale; a scale of 0 does.
    CHECK_FALSE(check(p).has_value());
    p.scale = 0;
    REQUIRE(check(p));
    CHECK(check(p)->parameter == &parameter::scale);

    Parameters r;
    r.demand = Demand::rate;
    r.rate_veh_per_h = 1200;
    r.seed = 1;
    CHECK(command_args(r) == std::vector<std::string>{"--rate", "1200", "--seed", "1", "--duration", "3600",
                                                      "--warmup", "0", "--aggressive", "0.15", "--emergency", "0.03"});
    CHECK(parameters_from_json(parameters_json(r)).demand == Demand::rate);

    // Keys: v5 for these kinds, and the kind's parameters enter them.
    RunInputs a{p, "SUMO", "s"}, b{r, "SUMO", "s"};
    a.parameters.scale = 2.5;
    const auto ka = job_key(a), kb = job_key(b);
    CHECK(ka != kb);
    a.parameters.scale = 3;
    CHECK(job_key(a) != ka);
    a.parameters.scale = 2.5;
    a.parameters.density_veh_per_km = 99;  // does not apply: the same run
    CHECK(job_key(a) == ka);
    b.parameters.rate_veh_per_h = 1300;
    CHECK(job_key(b) != kb);
    // sha256sum of the v5 text docs/TRAFFIC.md gives for run a:
    // printf 'davn traffic job v5\nsumo SUMO\nscenario s\ndemand scale\nstep_ms 400\nscale 2.5\nseed 7\n'\
    //        'duration 60000\nwarmup 0\n' | sha256sum
    CHECK(ka == "d18be93dd3b3c565bf4caf6694c5c7c6151f71500b930a28cb9e2729de3f552b");
}

TEST_CASE("a run's flags are the table's, in its order, and read back", "[traffic][parameters]") {
    // The command the sweeps planned before the table (jobs.json of the
    // default sweep, davn 0.1.0): the table must write the same words.
    CHECK(command_args(report_run()) == std::vector<std::string>{"--density", "25", "--seed", "1", "--duration",
                                                                 "3600", "--warmup", "0", "--aggressive", "0.15",
                                                                 "--emergency", "0.03"});
    Parameters p;
    p.density_veh_per_km = 12.345678901234567;
    p.seed = 2147483647;
    p.duration_ms = 60'400;
    p.warmup_ms = 1'808'000;
    p.aggressive_share = 0.1;
    p.emergency_share = 1.0 / 3.0;
    const auto args = command_args(p);
    REQUIRE(args.size() == 12);
    CHECK(args[5] == "60.4");
    Parameters q;
    for_each_parameter_of(
        [&](const ParameterInfo& info, auto& v) {
            const auto at = std::find(args.begin(), args.end(), "--" + std::string(info.name));
            REQUIRE(at != args.end());
            parse_value(info, *(at + 1), v);
        },
        q);
    // Shortest round-trip texts give every double back exactly.
    CHECK(q.density_veh_per_km == p.density_veh_per_km);
    CHECK(q.seed == p.seed);
    CHECK(q.duration_ms == p.duration_ms);
    CHECK(q.warmup_ms == p.warmup_ms);
    CHECK(q.aggressive_share == p.aggressive_share);
    CHECK(q.emergency_share == p.emergency_share);
}

TEST_CASE("a flag that is not a value names the flag", "[traffic][parameters][errors]") {
    double d = 0;
    std::uint64_t s = 0;
    std::int64_t ms = 0;
    CHECK_THROWS_WITH(parse_value(parameter::density, "ten", d), "invalid --density 'ten': expected a number");
    CHECK_THROWS_WITH(parse_value(parameter::density, "10x", d), "invalid --density '10x': expected a number");
    CHECK_THROWS_WITH(parse_value(parameter::seed, "-1", s), "invalid --seed '-1': expected a whole number >= 0");
    CHECK_THROWS_WITH(parse_value(parameter::seed, "1.5", s), "invalid --seed '1.5': expected a whole number >= 0");
    CHECK_THROWS_WITH(parse_value(parameter::duration, "1.0001", ms),
                      "invalid --duration '1.0001': finer than a millisecond");
    CHECK_THROWS_AS(parse_value(parameter::seed, "x", s), davn::UsageError);
}

TEST_CASE("each rule names its parameter", "[traffic][parameters][errors]") {
    struct Row {
        void (*change)(Parameters&);
        const ParameterInfo* parameter;
        std::string value, rule;
    };
    // The rules of D2 and SUMO's seed range (docs/TRAFFIC.md).
    const Row rows[] = {
        {[](Parameters& p) { p.density_veh_per_km = 0; }, &parameter::density, "0", "must be a number above 0"},
        {[](Parameters& p) { p.seed = 2147483648u; }, &parameter::seed, "2147483648",
         "SUMO takes seeds from 0 to 2147483647"},
        {[](Parameters& p) { p.duration_ms = 1000; }, &parameter::duration, "1 s",
         "must be a positive multiple of the 0.4 s step"},
        {[](Parameters& p) { p.warmup_ms = -400; }, &parameter::warmup, "-0.4 s",
         "must be a non-negative multiple of the 0.4 s step"},
        {[](Parameters& p) { p.emergency_share = 1.5; }, &parameter::emergency, "1.5", "must lie in [0, 1]"},
    };
    for (const auto& row : rows) {
        auto p = report_run();
        row.change(p);
        const auto problem = check(p);
        INFO(row.rule);
        REQUIRE(problem);
        CHECK(problem->parameter == row.parameter);
        CHECK(problem->value == row.value);
        CHECK(problem->rule == row.rule);
        CHECK(problem->other == nullptr);
    }
    auto p = report_run();
    p.aggressive_share = 0.9;
    p.emergency_share = 0.2;
    const auto both = check(p);
    REQUIRE(both);
    CHECK(both->other == &parameter::emergency);
    CHECK_THROWS_WITH(validate(p), "invalid --aggressive 0.9 with --emergency 0.2: the shares sum above 1");
    CHECK_FALSE(check(report_run()).has_value());
}

TEST_CASE("the manifest's parameters are the table's JSON keys, both ways", "[traffic][parameters]") {
    const auto j = parameters_json(report_run());
    // The keys manifests have held since davn-traffic-run/1 (docs/TRAFFIC.md).
    CHECK(j == nlohmann::json::parse(R"({"density_veh_per_km": 25.0, "seed": 1, "duration_ms": 3600000,
        "warmup_ms": 0, "aggressive_share": 0.15, "emergency_share": 0.03})"));
    const auto back = parameters_from_json(j);
    CHECK(parameters_json(back) == j);
    auto missing = j;
    missing.erase("warmup_ms");
    CHECK_THROWS(parameters_from_json(missing));
}

TEST_CASE("the job key is its frozen definition, and every parameter enters it", "[traffic][parameters]") {
    RunInputs in{report_run(), "Eclipse SUMO sumo Version 1.15.0",
                 "b69fc1b03de8a859eb9c7ad471bcd70a8853dd07bd60e13650ab965bcba3b34d"};
    in.parameters.density_veh_per_km = 10;
    // The key of the default sweep's first run (runs/12ccbb2398df6b08), as
    // the build before the table planned it: the definition did not move.
    const auto key = job_key(in);
    CHECK(key == "12ccbb2398df6b08d7c64e2959e47542f51ce36d406cf77364b68024acda99ee");
    std::set<std::string> keys{key};
    // A change to any parameter is another run; a new parameter that is left
    // out of the key fails here.
    for_each_parameter_of(
        [&]<class T>(const ParameterInfo& info, T& v) {
            const T before = v;
            v = static_cast<T>(v + 1);
            INFO(info.name);
            CHECK(keys.insert(job_key(in)).second);
            v = before;
        },
        in.parameters);
    CHECK(job_key(in) == key);
}
