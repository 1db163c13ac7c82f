// SPDX-License-Identifier: MIT
#include "common/data.hpp"
#include "common/error.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <optional>
#include <string>

namespace fs = std::filesystem;

namespace {

// DAVN_DATA_DIR set (or unset, for nullptr) for one test case, then restored.
class DataDirVariable {
public:
    explicit DataDirVariable(const char* value) {
        if (const char* old = std::getenv("DAVN_DATA_DIR")) {
            m_saved = old;
        }
        set(value);
    }
    ~DataDirVariable() { set(m_saved ? m_saved->c_str() : nullptr); }
    DataDirVariable(const DataDirVariable&) = delete;
    DataDirVariable& operator=(const DataDirVariable&) = delete;

private:
    static void set(const char* value) {
        if (value != nullptr) {
            ::setenv("DAVN_DATA_DIR", value, 1);
        } else {
            ::unsetenv("DAVN_DATA_DIR");
        }
    }
    std::optional<std::string> m_saved;
};

} // namespace

TEST_CASE("DAVN_DATA_DIR names the data folder", "[common][data]") {
    // The source tree's data/ holds scenarios/ring, as share/davn does.
    const auto data = davn::test::source_dir() / "data";
    DataDirVariable var(data.c_str());
    CHECK(davn::data_dir() == data);
}

TEST_CASE("DAVN_DATA_DIR without the scenario is refused", "[common][data]") {
    davn::test::TempDir dir;
    DataDirVariable var(dir.path().c_str());
    CHECK_THROWS_WITH(davn::data_dir(),
                      "cannot use DAVN_DATA_DIR '" + dir.path().string() + "': it holds no scenarios/ring");
}

TEST_CASE("without DAVN_DATA_DIR the places tried are named", "[common][data]") {
    // The test binary has no share/davn beside it or above it; empty counts as unset.
    const auto bin = fs::read_symlink("/proc/self/exe").parent_path();
    const auto message = "cannot find davn's data (scenarios/ring) in '" +
                         (bin / "../share/davn").lexically_normal().string() + "' or '" +
                         (bin / "share/davn").string() + "': set DAVN_DATA_DIR to the folder that holds it";
    for (const char* value : {static_cast<const char*>(nullptr), ""}) {
        DataDirVariable var(value);
        CHECK_THROWS_WITH(davn::data_dir(), message);
    }
}
