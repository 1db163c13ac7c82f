// SPDX-License-Identifier: MIT
#include "formats/h5.hpp"
#include "formats/hash.hpp"

#include "common/error.hpp"
#include "common/process.hpp"
#include "common/sha256.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <thread>

namespace h5 = davn::formats::h5;
using davn::test::TempDir;

namespace {

void write_sample(const std::filesystem::path& path, const h5::DatasetOptions& big, std::int64_t count = 42) {
    auto f = h5::File::create(path);
    auto& root = f.root();
    root.set_attr("schema_version", "test-v1");
    root.set_attr("count", count);
    root.set_attr("ratio", 0.25);
    root.set_attr("flag", true);
    const std::vector<std::string> names{"a", "bé", ""};
    root.set_attr("names", std::span<const std::string>(names));
    auto g = root.create_group("steps");
    auto ds = g.create_dataset("time", h5::Type::float64, {0}, big);
    std::vector<double> t(1000);
    for (std::size_t i = 0; i < t.size(); ++i) {
        t[i] = 0.4 * static_cast<double>(i);
    }
    ds.append(std::span<const double>(t).subspan(0, 300));
    ds.append(std::span<const double>(t).subspan(300));
    ds.set_attr("units", "s");
    const std::vector<std::int32_t> m{1, 2, 3, 4, 5, 6};
    root.write("matrix", std::span<const std::int32_t>(m), {2, 3});
    root.write_strings("ids", names);
    auto b = root.create_dataset("mask", h5::Type::boolean, {3});
    const std::vector<std::uint8_t> mask{1, 0, 1};
    b.write_bools(mask);
    f.close();
}

} // namespace

TEST_CASE("h5 round-trips datasets and attributes", "[pipeline][h5]") {
    TempDir dir;
    h5::DatasetOptions opt;
    opt.chunk = {256};
    opt.extensible = true;
    opt.gzip_level = 4;
    opt.shuffle = true;
    opt.fletcher32 = true;
    write_sample(dir / "a.h5", opt);

    const auto f = h5::File::open(dir / "a.h5");
    const auto& root = f.root();
    CHECK(root.attr_string("schema_version") == "test-v1");
    CHECK(root.attr_int("count") == 42);
    CHECK(root.attr_double("ratio") == 0.25);
    CHECK(root.attr("flag").type == h5::Type::boolean);
    CHECK(root.attr_int("flag") == 1);
    CHECK(root.attr_strings("names") == std::vector<std::string>{"a", "bé", ""});
    CHECK(root.attr_names() == std::vector<std::string>{"count", "flag", "names", "ratio", "schema_version"});

    const auto time = root.open_dataset("/steps/time");
    CHECK(time.type() == h5::Type::float64);
    CHECK(time.dims() == std::vector<std::uint64_t>{1000});
    CHECK(time.filters() == "shuffle,deflate(4),fletcher32");
    std::vector<double> rows;
    time.read_rows(299, 3, rows);
    REQUIRE(rows.size() == 3);
    CHECK_THAT(rows[1], Catch::WithinRel(0.4 * 300, 1e-15));
    CHECK(time.attr_string("units") == "s");

    const auto m = root.open_dataset("matrix");
    CHECK(m.dims() == std::vector<std::uint64_t>{2, 3});
    std::vector<std::int32_t> row;
    m.read_rows(1, 1, row);
    CHECK(row == std::vector<std::int32_t>{4, 5, 6});
    CHECK(root.open_dataset("ids").read_strings() == std::vector<std::string>{"a", "bé", ""});
    CHECK(root.open_dataset("mask").read<std::uint8_t>() == std::vector<std::uint8_t>{1, 0, 1});
    CHECK(h5::dataset_paths(root) == std::vector<std::string>{"/ids", "/mask", "/matrix", "/steps/time"});
    CHECK(root.exists("/steps/time"));
    CHECK_FALSE(root.exists("/nope/time"));
}

TEST_CASE("h5 files are byte-identical across runs", "[pipeline][h5][determinism]") {
    TempDir dir;
    h5::DatasetOptions opt;
    opt.chunk = {128};
    opt.extensible = true;
    opt.gzip_level = 1;
    opt.shuffle = true;
    opt.fletcher32 = true;
    write_sample(dir / "a.h5", opt);
    // Timestamps have 1 s resolution: only a run in a later second can show them.
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    write_sample(dir / "b.h5", opt);
    CHECK(davn::sha256_file(dir / "a.h5") == davn::sha256_file(dir / "b.h5"));
}

TEST_CASE("content hash ignores storage and excluded attributes but sees content", "[pipeline][h5]") {
    TempDir dir;
    h5::DatasetOptions gz;
    gz.chunk = {64};
    gz.extensible = true;
    gz.gzip_level = 6;
    h5::DatasetOptions plain;
    plain.chunk = {500};
    plain.extensible = true;
    write_sample(dir / "a.h5", gz);
    write_sample(dir / "b.h5", plain);
    const std::vector<std::string> none;
    const auto ha = h5::content_hash(h5::File::open(dir / "a.h5"), none);
    CHECK(ha.size() == 64);
    CHECK(ha == h5::content_hash(h5::File::open(dir / "b.h5"), none));
    CHECK(davn::sha256_file(dir / "a.h5") != davn::sha256_file(dir / "b.h5"));

    // A changed root attribute changes the hash, unless that attribute is excluded.
    write_sample(dir / "c.h5", gz, 43);
    const std::vector<std::string> excl{"count"};
    CHECK(h5::content_hash(h5::File::open(dir / "c.h5"), none) != ha);
    CHECK(h5::content_hash(h5::File::open(dir / "c.h5"), excl) == h5::content_hash(h5::File::open(dir / "a.h5"), excl));
}

TEST_CASE("h5 errors name the file and object", "[pipeline][h5][errors]") {
    TempDir dir;
    CHECK_THROWS_WITH(h5::File::open(dir / "missing.h5"),
                      Catch::Matches("cannot open '.*missing.h5': no such file"));
    davn::test::write_file(dir / "text.h5", "not hdf5");
    CHECK_THROWS_WITH(h5::File::open(dir / "text.h5"), Catch::Matches("cannot open '.*text.h5': not an HDF5 file"));
    write_sample(dir / "a.h5", [] {
        h5::DatasetOptions o;
        o.chunk = {16};
        o.extensible = true;
        return o;
    }());
    const auto f = h5::File::open(dir / "a.h5");
    CHECK_THROWS_WITH(f.root().open_dataset("/steps/nope"), Catch::EndsWith("a.h5:/steps/nope"));
    CHECK_THROWS_WITH(f.root().attr_string("nope"), Catch::StartsWith("missing attribute 'nope' of"));
    std::vector<double> out;
    CHECK_THROWS_WITH(f.root().open_dataset("/steps/time").read_rows(999, 2, out),
                      Catch::EndsWith("it has 1000 rows"));
}

TEST_CASE("h5 failures inside HDF5 become errors naming the file, the object and HDF5's reason", "[pipeline][h5][errors]") {
    TempDir dir;
    h5::DatasetOptions checked;
    checked.chunk = {100};
    checked.extensible = true;
    checked.fletcher32 = true;
    write_sample(dir / "a.h5", checked);
    SECTION("a file that cannot be made") {
        CHECK_THROWS_WITH(h5::File::create(dir / "no" / "such.h5"),
                          "cannot create '" + (dir / "no" / "such.h5").string() +
                              "': unable to create file (No such file or directory)");
    }
    SECTION("a file cut short") {
        const auto bytes = davn::test::read_file(dir / "a.h5");
        davn::test::write_file(dir / "cut.h5", bytes.substr(0, 4000));
        CHECK_THROWS_WITH(h5::File::open(dir / "cut.h5"),
                          "cannot open '" + (dir / "cut.h5").string() +
                              "': unable to open file (truncated file: eof = 4000, sblock->base_addr = 0, stored_eof = " +
                              std::to_string(bytes.size()) + ")");
    }
    SECTION("an object that exists already") {
        auto f = h5::File::open_for_update(dir / "a.h5");
        CHECK_THROWS_WITH(f.root().create_group("steps"),
                          Catch::StartsWith("cannot create group " + (dir / "a.h5").string() + ":/steps: "));
        CHECK_THROWS_WITH(f.root().create_dataset("matrix", h5::Type::int32, {2}),
                          Catch::StartsWith("cannot create dataset " + (dir / "a.h5").string() + ":/matrix: "));
    }
    SECTION("a file opened read-only is not written") {
        const auto f = h5::File::open(dir / "a.h5");
        auto time = f.root().open_dataset("/steps/time");
        const std::vector<double> more(100, 1.0);
        CHECK_THROWS_WITH(time.append(std::span<const double>(more)),
                          Catch::StartsWith("cannot append to " + (dir / "a.h5").string() + ":/steps/time: "));
        auto steps = f.root().open_group("steps");
        CHECK_THROWS_WITH(steps.set_attr("units", "s"),
                          Catch::StartsWith("cannot create attribute 'units' of " + (dir / "a.h5").string() +
                                            ":/steps: "));
    }
    SECTION("a damaged chunk") {
        std::uint64_t offset = 0;
        {
            const auto f = h5::File::open(dir / "a.h5");
            offset = f.root().open_dataset("/steps/time").chunk_extents().at(3).offset;
        }
        {
            std::fstream f(dir / "a.h5", std::ios::in | std::ios::out | std::ios::binary);
            f.seekp(static_cast<std::streamoff>(offset + 10));
            f.put('\x7f');
        }
        const auto f = h5::File::open(dir / "a.h5");
        std::vector<double> rows;
        const auto time = f.root().open_dataset("/steps/time");
        CHECK_NOTHROW(time.read_rows(0, 300, rows));  // the chunks before it
        CHECK_THROWS_WITH(time.read_rows(250, 100, rows),
                          "cannot read rows 250..350 of " + (dir / "a.h5").string() +
                              ":/steps/time: can't read data (data error detected by Fletcher32 checksum)");
        // The next failure has its own reason, not that one's.
        CHECK_THROWS_WITH(f.root().open_group("/steps").set_attr("x", 1.0),
                          Catch::StartsWith("cannot create attribute 'x' of ") &&
                              !Catch::Contains("Fletcher32"));
    }
}

TEST_CASE("h5 failures print nothing, on any thread, and a file that cannot be closed is let go",
          "[pipeline][h5][errors]") {
    // In a child whose stderr is a file: past a file-size limit every write
    // fails (EFBIG), on a thread other than the main one, then the flush of
    // what is left and the close in the destructor.
    TempDir dir;
    const auto err = dir / "stderr.txt";
    davn::ExitStatus status;
    const auto out = davn::run_forked(
        [&] {
            const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            ::dup2(fd, 2);
            ::close(fd);
            std::signal(SIGXFSZ, SIG_IGN);
            const rlimit limit{64 * 1024, RLIM_INFINITY};
            ::setrlimit(RLIMIT_FSIZE, &limit);
            std::string messages;
            std::thread writer([&] {
                auto f = h5::File::create(dir / "big.h5");
                h5::DatasetOptions o;
                o.chunk = {4096};
                o.extensible = true;
                auto ds = f.root().create_dataset("x", h5::Type::float64, {0}, o);
                const std::vector<double> block(4096, 1.5);
                try {
                    for (int i = 0; i < 8; ++i) ds.append(std::span<const double>(block));
                } catch (const davn::Error& e) {
                    messages += std::string(e.what()) + "\n";
                }
                try {
                    for (int i = 0; i < 200; ++i) f.root().set_attr(fmt::format("a{}", i), std::string(400, 'x'));
                    f.close();
                } catch (const davn::Error& e) {
                    messages += std::string(e.what()) + "\n";
                }
            });
            writer.join();
            return messages;
        },
        status);
    REQUIRE(out.has_value());
    INFO(*out);
    CHECK_THAT(*out, Catch::StartsWith("cannot append to " + (dir / "big.h5").string() +
                                       ":/x: can't write data (File too large)\n"));
    CHECK_THAT(*out, Catch::Contains("\ncannot flush '" + (dir / "big.h5").string() + "': ") &&
                         Catch::EndsWith("(File too large)\n"));
    CHECK(std::count(out->begin(), out->end(), '\n') == 2);
    CHECK(davn::test::read_file(err).empty());
}
