// SPDX-License-Identifier: MIT
#include "pipeline/isolated.hpp"

#include "common/error.hpp"

#include <catch2/catch.hpp>

using davn::pipeline::read_isolated_json;
using davn::pipeline::result_field;

TEST_CASE("a child's result comes back as named fields, with errors naming the file it read",
          "[pipeline][isolated]") {
    const std::filesystem::path file = "t.h5";  // what the child reads, named in messages
    const auto r = read_isolated_json(file, [] { return nlohmann::json{{"steps", 100}, {"records", 4000}}; });
    CHECK(result_field<std::uint64_t>(r, "steps", file) == 100);
    CHECK(result_field<std::uint64_t>(r, "records", file) == 4000);
    CHECK_THROWS_WITH(result_field<std::uint64_t>(r, "collisions", file),
                      Catch::StartsWith("cannot take 'collisions' from the reader of 't.h5': "));
    CHECK_THROWS_WITH(result_field<std::string>(r, "steps", file),
                      Catch::StartsWith("cannot take 'steps' from the reader of 't.h5': "));
    CHECK_THROWS_WITH(read_isolated_json(file, [] { return nlohmann::json::array({1, 2}); }),
                      "cannot read what the reader of 't.h5' returned: not a JSON object");
    // The child's own error comes back as it was, with its class.
    CHECK_THROWS_AS(read_isolated_json(file, []() -> nlohmann::json { throw davn::UsageError("bad"); }),
                    davn::UsageError);
    CHECK_THROWS_WITH(read_isolated_json(file, []() -> nlohmann::json { throw davn::Error("cannot open 't.h5'"); }),
                      "cannot open 't.h5'");
}
