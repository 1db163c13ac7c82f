// SPDX-License-Identifier: MIT
#include "common/error.hpp"
#include "common/text.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

TEST_CASE("seconds print in their shortest exact form and read back", "[common][text]") {
    struct Row { std::int64_t ms; const char* text; };
    const Row rows[] = {{0, "0"}, {400, "0.4"}, {3'600'000, "3600"}, {60'400, "60.4"}, {250, "0.25"}, {1, "0.001"}};
    for (const auto& r : rows) {
        CHECK(davn::seconds_text(r.ms) == r.text);
        CHECK(davn::parse_seconds_ms(r.text, "--duration") == r.ms);
    }
    CHECK(davn::parse_seconds_ms(" 3600.000 ", "--duration") == 3'600'000);
}

TEST_CASE("bad seconds name what was given", "[common][text]") {
    const auto message = [](const char* text) {
        try {
            davn::parse_seconds_ms(text, "--warmup");
        } catch (const davn::UsageError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK(message("-4") == "invalid --warmup '-4': expected seconds as a non-negative decimal");
    CHECK(message("1.2.3") == "invalid --warmup '1.2.3': expected seconds as a non-negative decimal");
    CHECK(message("0.0004") == "invalid --warmup '0.0004': finer than a millisecond");
    CHECK(message("9999999999999") == "invalid --warmup '9999999999999': too large");
}

TEST_CASE("nearest suggests a likely typo only", "[common][text]") {
    const std::vector<std::string> keys{"uav.range_m", "uav.tx_power_w", "channel.los_a"};
    CHECK(davn::nearest("uav.rang_m", keys) == "uav.range_m");
    CHECK(davn::nearest("uav.range", keys) == "uav.range_m");
    CHECK(davn::nearest("totally.different", keys).empty());
}

TEST_CASE("messages suggest the nearest word, list the allowed ones and name places", "[common][text]") {
    const std::vector<std::string> keys{"traffic.densities", "traffic.seeds"};
    CHECK(davn::did_you_mean("traffic.density", keys) == "; did you mean 'traffic.densities'?");
    CHECK(davn::did_you_mean("colour", keys).empty());
    const std::vector<std::string> two{"all", "none"}, four{"report", "hover", "random-waypoint", "greedy"};
    CHECK(davn::quoted_choices(two) == "\"all\" or \"none\"");
    CHECK(davn::quoted_choices(four) == "\"report\", \"hover\", \"random-waypoint\" or \"greedy\"");
    CHECK(davn::quoted_choices(std::vector<std::string>{"one"}) == "\"one\"");
    CHECK(davn::file_place("s.toml", 5, 12) == "s.toml:5:12");
    CHECK(davn::file_place("s.toml", 0, 0) == "s.toml");
}

TEST_CASE("small text helpers", "[common][text]") {
    CHECK(davn::trim("  a b \n") == "a b");
    CHECK(davn::split_lines("a\n\nb") == std::vector<std::string>{"a", "", "b"});
    CHECK(davn::lower_first("Error parsing") == "error parsing");
    CHECK(davn::lower_first("") == "");
    CHECK(davn::lower_first("TRACE is required") == "TRACE is required");
}
