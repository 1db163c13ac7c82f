// SPDX-License-Identifier: MIT
// davn validate on deliberately broken files: each kind of breakage is
// listed with its place, and the command exits 1.
#include "models/step.hpp"
#include "pipeline/config.hpp"
#include "formats/dataset.hpp"
#include "formats/h5.hpp"
#include "formats/hash.hpp"
#include "pipeline/validate.hpp"
#include "tests/support/run.hpp"
#include "common/sha256.hpp"

#include <catch2/catch.hpp>

#include <fstream>

namespace fs = std::filesystem;
namespace h5 = davn::formats::h5;
using davn::pipeline::Violation;

namespace {

// A dataset of `steps` steps written through the real writer, with step
// results made here so that each test can plant one wrong value.
struct Planted {
    double z = 120.0;
    std::uint32_t uncovered = 2;
    std::int8_t heading = 0;
};

void write_dataset(const fs::path& path, int steps, const Planted& bad_at_3) {
    davn::pipeline::Config config;
    davn::formats::DatasetInfo prov;
    prov.config = davn::pipeline::normalised_text(config);
    prov.trace_content_hash = std::string(64, '0');  // no trace: a placeholder hash
    davn::formats::DatasetWriter w(path, prov, {4, false, {}});
    davn::models::StepResult r;
    auto fill = [](auto& v, auto x) { v.assign(4, x); };
    fill(r.vehicles, 2u);
    fill(r.in_range, 3u);
    for (auto* v : {&r.mean_delay_s, &r.mean_delay1_s, &r.mean_delay2_s, &r.d2v_energy_mean_j, &r.d2v_energy_sum_j,
                    &r.d2d_energy_sum_j, &r.move_energy_j, &r.mean_energy_j, &r.sojourn1_s, &r.sojourn2_s,
                    &r.load, &r.mean_risky_time_s, &r.mean_blocking_time_s}) {
        fill(*v, 1e-5);
    }
    fill(r.miss_share, 0.0);
    fill(r.unstable, std::uint8_t{0});
    std::vector<double> x(4, 0.0), y(4, 0.0), z(4, 120.0);
    std::vector<std::int8_t> heading(4, 0);
    for (int t = 0; t < steps; ++t) {
        const bool bad = t == 3;
        z[1] = bad ? bad_at_3.z : 120.0;
        heading[2] = bad ? bad_at_3.heading : 0;
        r.uncovered = bad ? bad_at_3.uncovered : 2;
        w.add_step(0.4 * t, {x, y, z, heading}, r, 0, 10, {}, {}, {});
    }
    w.finish();
}

bool has(const std::vector<Violation>& v, const std::string& where, const std::string& what) {
    for (const auto& e : v) {
        if (e.where == where && e.what.find(what) != std::string::npos) {
            return true;
        }
    }
    return false;
}

// Inverts the byte at each offset of the file.
void flip_bytes(const fs::path& path, const std::vector<std::streamoff>& offsets) {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    for (const auto at : offsets) {
        f.seekg(at);
        char c = 0;
        f.read(&c, 1);
        c = static_cast<char>(~c);
        f.seekp(at);
        f.write(&c, 1);
    }
}

std::string listing(const std::vector<Violation>& v) {
    std::string s;
    for (const auto& e : v) {
        s += e.where + ": " + e.what + "\n";
    }
    return s;
}

} // namespace

TEST_CASE("validate accepts a well-formed dataset", "[pipeline][validate]") {
    davn::test::TempDir dir;
    write_dataset(dir / "ok.h5", 10, {});
    const auto r = davn::pipeline::validate_file(dir / "ok.h5");
    INFO(listing(r.violations));
    CHECK(r.violations.empty());
    CHECK(r.content_hash.size() == 64);
    const auto cli = davn::test::run_davn({"validate", (dir / "ok.h5").string()});
    CHECK(cli.status == 0);
    CHECK_THAT(cli.out, Catch::Contains("ok.h5: ok (dataset-v2)") && Catch::Contains("content_hash " + r.content_hash));
}

TEST_CASE("validate lists every broken invariant of a dataset", "[pipeline][validate][errors]") {
    davn::test::TempDir dir;
    // 10 vehicles, 4 UAVs serving 2 each: 2 uncovered is right, 5 is not.
    write_dataset(dir / "bad.h5", 10, {.z = 151.5, .uncovered = 5, .heading = 2});
    const auto r = davn::pipeline::validate_file(dir / "bad.h5");
    INFO(listing(r.violations));
    CHECK(r.violations.size() == 3);
    CHECK(has(r.violations, "/observations", "z outside [100, 150] at step 3: UAV 2 z = 151.5"));
    CHECK(has(r.violations, "/observations", "heading not in {-1, 0, 1} at step 3: UAV 3 heading = 2"));
    CHECK(has(r.violations, "/details/uncovered_vehicles",
              "served vehicles plus uncovered differ from the step's vehicles at step 3: 8 served + 5 uncovered != 10"));
    const auto cli = davn::test::run_davn({"validate", (dir / "bad.h5").string()});
    CHECK(cli.status == 1);
    CHECK_THAT(cli.err, Catch::Contains("does not conform to dataset-v2: 3 violations"));
}

TEST_CASE("validate reports missing parts, wrong types and shapes", "[pipeline][validate][errors]") {
    davn::test::TempDir dir;
    {
        auto f = h5::File::create(dir / "thin.h5");
        f.root().set_attr("schema_version", "dataset-v1");
        f.root().set_attr("seed", 1.5);  // a float where uint64 is required
        const std::vector<float> t{0.f, 0.4f};
        auto ds = f.root().write("time", std::span<const float>(t));
        ds.set_attr("units", "s");
        ds.set_attr("long_name", "time");
        const std::vector<std::int32_t> c{0, 0, 0};
        f.root().write("collisions", std::span<const std::int32_t>(c));
        f.close();
    }
    const auto r = davn::pipeline::validate_file(dir / "thin.h5");
    INFO(listing(r.violations));
    CHECK(has(r.violations, "/@config", "missing required attribute"));
    CHECK(has(r.violations, "/@seed", "has type float64, expected uint64"));
    CHECK(has(r.violations, "/details", "missing required group"));
    CHECK(has(r.violations, "/observations", "missing required dataset"));
    CHECK(has(r.violations, "/time", "has dtype float32, expected float64"));
    CHECK(has(r.violations, "/collisions", "dimension 0 has T = 3 where T = 2 elsewhere"));
    CHECK(has(r.violations, "/collisions@units", "missing required attribute"));
}

TEST_CASE("validate names an unknown or absent layout", "[pipeline][validate][errors]") {
    davn::test::TempDir dir;
    {
        auto f = h5::File::create(dir / "none.h5");
        f.close();
        auto g = h5::File::create(dir / "future.h5");
        g.root().set_attr("schema_version", "dataset-v9");
        g.close();
    }
    auto r = davn::pipeline::validate_file(dir / "none.h5");
    REQUIRE(r.violations.size() == 1);
    CHECK(r.violations[0].what == "missing: the file declares no layout");
    r = davn::pipeline::validate_file(dir / "future.h5");
    REQUIRE(r.violations.size() == 1);
    CHECK_THAT(r.violations[0].what, Catch::StartsWith("unknown schema_version 'dataset-v9' (this build knows "));
    davn::test::write_file(dir / "text.h5", "plain text");
    const auto cli = davn::test::run_davn({"validate", (dir / "text.h5").string()});
    CHECK(cli.status == 1);
    CHECK_THAT(cli.err, Catch::Contains("not an HDF5 file"));
}

TEST_CASE("validate detects corrupted chunk bytes through the checksums", "[pipeline][validate][errors]") {
    davn::test::TempDir dir;
    write_dataset(dir / "ds.h5", 3000, {});
    REQUIRE(davn::pipeline::validate_file(dir / "ds.h5").violations.empty());
    // Flip one byte in the middle of the second chunk of /observations.
    const auto chunks = h5::File::open(dir / "ds.h5").root().open_dataset("/observations").chunk_extents();
    REQUIRE(chunks.size() == 3);  // 3000 steps in chunks of 1024
    flip_bytes(dir / "ds.h5", {static_cast<std::streamoff>(chunks[1].offset + chunks[1].size / 2)});
    const auto cli = davn::test::run_davn({"validate", (dir / "ds.h5").string()});
    CHECK(cli.status == 1);
    CHECK_THAT(cli.out, Catch::Contains("ds.h5:/observations: can't read data (data error detected by Fletcher32 checksum)"));
}

TEST_CASE("validate reports a file with damaged metadata instead of crashing", "[pipeline][validate][errors]") {
    // Flipping a byte every KiB through the second half of the file damages
    // HDF5's own metadata too; the library may abort on that (it does here:
    // free() of a bad pointer while listing links). davn must still exit 1
    // with an error naming the file.
    davn::test::TempDir dir;
    write_dataset(dir / "ds.h5", 3000, {});
    std::vector<std::streamoff> every_kib;
    const auto size = static_cast<std::streamoff>(fs::file_size(dir / "ds.h5"));
    for (auto at = size / 2; at < size - 4096; at += 1024) {
        every_kib.push_back(at);
    }
    flip_bytes(dir / "ds.h5", every_kib);
    for (const char* command : {"validate", "inspect"}) {
        const auto cli = davn::test::run_davn({command, (dir / "ds.h5").string()});
        INFO(command << ": " << cli.err);
        CHECK(cli.status == 1);
        CHECK_THAT(cli.err, Catch::Contains("davn: error: ") && Catch::Contains("ds.h5"));
    }
}

TEST_CASE("validate proves the content against the hash stored at writing", "[pipeline][validate][integrity]") {
    davn::test::TempDir dir;
    write_dataset(dir / "ds.h5", 10, {});
    const auto before = davn::pipeline::validate_file(dir / "ds.h5");
    REQUIRE(before.violations.empty());
    {
        // An edit that keeps the file well formed: another seed.
        auto f = h5::File::open_for_update(dir / "ds.h5");
        f.root().set_attr("seed", std::uint64_t{2});
        f.close();
    }
    const auto r = davn::pipeline::validate_file(dir / "ds.h5");
    INFO(listing(r.violations));
    REQUIRE(r.violations.size() == 1);
    CHECK(r.violations[0].where == "/@content_hash");
    CHECK_THAT(r.violations[0].what, Catch::Contains("the file was damaged or changed after it was written"));
    CHECK(r.content_hash != before.content_hash);
    // Reading it is refused too.
    CHECK_THROWS_WITH(davn::formats::DatasetReader(dir / "ds.h5"),
                      Catch::Contains("its content does not match its content hash"));
    // --quick checks the structure only.
    CHECK(davn::pipeline::validate_file(dir / "ds.h5", true).violations.empty());
    const auto quick = davn::test::run_davn({"validate", "--quick", (dir / "ds.h5").string()});
    CHECK(quick.status == 0);
    CHECK_THAT(quick.out, Catch::Contains("ds.h5: ok (dataset-v2, structure only)"));
    const auto full = davn::test::run_davn({"validate", (dir / "ds.h5").string()});
    CHECK(full.status == 1);
    CHECK_THAT(full.out, Catch::Contains("ds.h5: /@content_hash: is "));
}

TEST_CASE("every streamed dataset stores the digest of its values", "[pipeline][validate][integrity]") {
    davn::test::TempDir dir;
    write_dataset(dir / "ds.h5", 1500, {});
    const auto f = h5::File::open(dir / "ds.h5");
    std::size_t checked = 0;
    h5::visit(
        f.root(), [](const std::string&, const h5::Group&) {},
        [&](const std::string& path, const h5::Dataset& ds) {
            INFO(path);
            REQUIRE(ds.has_attr(h5::digest_attribute));
            CHECK(ds.attr_string(h5::digest_attribute) == davn::sha256_hex(std::string_view(
                                                               reinterpret_cast<const char*>(ds.read_bytes().data()),
                                                               ds.read_bytes().size())));
            ++checked;
        });
    CHECK(checked == 20);  // every dataset of dataset-v2 but /per_vehicle: the columns, /details/time and /details/uav
}
