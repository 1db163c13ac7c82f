// SPDX-License-Identifier: MIT
// dataset-v2 as written, and the reader giving the same columns for it and
// for the released dataset-v1 file.
#include "common/sha256.hpp"
#include "formats/dataset.hpp"
#include "formats/h5.hpp"
#include "formats/layout.hpp"
#include "pipeline/config.hpp"
#include "pipeline/validate.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

namespace fs = std::filesystem;
namespace h5 = davn::formats::h5;
using davn::test::run_davn;

namespace {

fs::path released(const std::string& name) { return davn::test::source_dir() / "tests/formats/released" / name; }

// Values equal element by element, NaN equal to NaN (the bytes, as the
// digests see them).
template <class T> bool same_values(const std::vector<T>& a, const std::vector<T>& b) {
    if constexpr (std::is_same_v<T, std::string>) {
        return a == b;
    } else {
        return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
    }
}

} // namespace

TEST_CASE("the reader gives the same columns and info for dataset-v1 and dataset-v2", "[formats][dataset][released]") {
    // The released dataset-v1 file is the released trace replayed with the
    // report's config; the same replay now writes dataset-v2.
    davn::test::TempDir dir;
    const auto v2_path = dir / "v2.h5";
    const auto r = run_davn({"replay", released("trace-v1.h5").string(), "-o", v2_path.string(), "-q"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    const davn::formats::DatasetReader v1(released("dataset-v1.h5"));
    const davn::formats::DatasetReader v2(v2_path);
    CHECK(v1.info().schema_version == "dataset-v1");
    CHECK(v2.info().schema_version == "dataset-v2");
    // A new model version changes values: the comparison is then no longer
    // of one content in two layouts.
    REQUIRE(v1.info().model_version == v2.info().model_version);

    const auto& a = v1.info();
    const auto& b = v2.info();
    // dataset-v2's config text gained uav.count before its release
    // (schemas/CHANGELOG.md); the same config otherwise, which the v1 text,
    // read with this build, normalises to.
    auto v1_config = a.config;
    v1_config.insert(v1_config.find("[uav]\n") + 6, "count = 4\n");
    CHECK(b.config == v1_config);
    CHECK(davn::pipeline::normalised_text(davn::pipeline::parse_config(a.config, "dataset-v1")) == b.config);
    CHECK(a.config_sha256 == davn::sha256_hex(a.config));
    CHECK(b.config_sha256 == davn::sha256_hex(b.config));
    CHECK(a.seed == b.seed);
    CHECK(a.trace_content_hash == b.trace_content_hash);
    CHECK(a.trace_sources == b.trace_sources);
    CHECK(a.trace_truncated == b.trace_truncated);
    CHECK(a.sumo_version == b.sumo_version);
    CHECK(a.step_length == b.step_length);
    CHECK(a.uav_count == b.uav_count);
    CHECK(a.leader_attributes == b.leader_attributes);
    CHECK(a.leader_attributes);  // the flags read as the bools they were
    CHECK(a.per_vehicle == b.per_vehicle);
    CHECK(a.trajectory_source == b.trajectory_source);
    CHECK(a.traffic == b.traffic);
    CHECK(a.content_hash != b.content_hash);  // the layouts differ

    const auto ca = v1.read(true);
    const auto cb = v2.read(true);
    std::size_t compared = 0;
    davn::formats::for_each_dataset_column(
        [&](const davn::formats::DatasetColumn& c, const auto& x, const auto& y) {
            INFO(c.path);
            CHECK(same_values(x, y));
            compared += x.empty() ? 0 : 1;
        },
        ca, cb);
    CHECK(compared == 18);  // every column but /per_vehicle, which neither file has
    CHECK(v1.observation_features() == v2.observation_features());
}

TEST_CASE("dataset-v2 names every axis by a scale in its own group and stores flags as int8",
          "[formats][dataset]") {
    davn::test::TempDir dir;
    const auto trace = dir / "trace.h5";
    auto r = run_davn({"ingest", (davn::test::source_dir() / "data/fixtures/ring-collision").string(), "-o",
                       trace.string()});
    REQUIRE(r.status == 0);
    const auto path = dir / "ds.h5";
    r = run_davn({"replay", trace.string(), "-o", path.string(), "-q", "--per-vehicle"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    {
        const auto f = h5::File::open(path);
        const auto& root = f.root();
        CHECK(root.attr_string("schema_version") == "dataset-v2");
        for (const char* name : {"leader_attributes", "per_vehicle", "trace_truncated"}) {
            INFO(name);
            CHECK(root.attr(name).type == h5::Type::int8);
        }
        const auto q = root.open_dataset("/details/queue_unstable");
        CHECK(q.type() == h5::Type::int8);
        CHECK(q.attr("flag_values").integers == std::vector<std::int64_t>{0, 1});
        CHECK(q.attr_string("flag_meanings") == "stable unstable");

        // Each axis on a scale of its group, as netCDF and xarray need.
        const std::pair<const char*, std::vector<std::string>> axes[] = {
            {"/observations", {"/time", "/uav", "/feature"}},
            {"/collisions", {"/time"}},
            {"/details/vehicles", {"/details/time"}},
            {"/details/energy_move", {"/details/time", "/details/uav"}},
            {"/details/queue_unstable", {"/details/time", "/details/uav"}},
            {"/per_vehicle/offset", {"/per_vehicle/time_edge"}},
            {"/per_vehicle/sinr", {"/per_vehicle/record"}},
        };
        for (const auto& [ds, scales] : axes) {
            const auto d = root.open_dataset(ds);
            for (std::size_t i = 0; i < scales.size(); ++i) {
                INFO(ds << " axis " << i);
                CHECK(d.attached_scales(static_cast<unsigned>(i)) == std::vector<std::string>{scales[i]});
            }
        }
        // The copies hold their coordinate's values; the axes without
        // values are netCDF's dimensions that are not variables.
        CHECK(root.open_dataset("/details/time").read_bytes() == root.open_dataset("/time").read_bytes());
        CHECK(root.open_dataset("/details/uav").read_bytes() == root.open_dataset("/uav").read_bytes());
        CHECK(root.open_dataset("/per_vehicle/time").read_bytes() == root.open_dataset("/time").read_bytes());
        const auto record = root.open_dataset("/per_vehicle/record");
        CHECK(record.is_scale());
        CHECK(record.dims() == root.open_dataset("/per_vehicle/sinr").dims());
        CHECK(record.attr_string("NAME") == h5::dimension_only_name(record.size()));
        CHECK(root.open_dataset("/per_vehicle/time_edge").size() == root.open_dataset("/time").size() + 1);
    }
    const auto ok = davn::pipeline::validate_file(path);
    CHECK(ok.schema_version == "dataset-v2");
    CHECK(ok.violations.empty());

    SECTION("the validator finds a copy that differs and flags of the wrong type or values") {
        {
            auto f = h5::File::open_for_update(path);
            auto& root = f.root();
            root.set_attr("per_vehicle", std::int64_t{1});
            const std::vector<std::int8_t> two{0, 2};
            root.open_dataset("/details/queue_unstable").set_attr("flag_values", std::span<const std::int8_t>(two));
            auto t = root.open_dataset("/details/time");
            std::vector<double> times = t.read<double>();
            times[3] += 0.1;
            t.write(std::span<const double>(times));
            f.close();
        }
        const auto bad = davn::pipeline::validate_file(path);
        std::string all;
        for (const auto& v : bad.violations) all += v.where + ": " + v.what + "\n";
        INFO(all);
        CHECK_THAT(all, Catch::Contains("/@per_vehicle: has type int64, expected flag"));
        CHECK_THAT(all, Catch::Contains("/details/queue_unstable@flag_values: is not [0, 1]"));
        CHECK_THAT(all, Catch::Contains("/details/time: differs from /time, which it copies"));
    }

    SECTION("the validator finds an axis whose scale is gone") {
        // HDF5's own API here cannot unlink; h5py (Debian's python3-h5py) can.
        const auto py = davn::test::run("/usr/bin/python3",
                                       {"-c", "import h5py, sys; f = h5py.File(sys.argv[1], 'r+'); del f['details/uav']",
                                        path.string()});
        REQUIRE(py.status == 0);
        const auto bad = davn::pipeline::validate_file(path);
        std::string all;
        for (const auto& v : bad.violations) all += v.where + ": " + v.what + "\n";
        INFO(all);
        CHECK_THAT(all, Catch::Contains("/details/energy_move: axis 1 needs the scale /details/uav, which is missing"));
    }
}

TEST_CASE("davn release takes datasets and traces of the layouts written now and says so for v1 files",
          "[formats][dataset][released][errors]") {
    davn::test::TempDir dir;
    auto r = run_davn({"release", released("dataset-v1.h5").string(), "--trace", released("trace-v1.h5").string(),
                       "-o", (dir / "bag").string(), "--name", "old", "--version", "1.0.0", "--date", "2024-01-01"});
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("it is a trace-v1, and this build releases trace-v2 (ingest its run again)"));
    CHECK_FALSE(fs::exists(dir / "bag"));
    // With a trace of this build, the dataset is the one refused.
    const auto trace = dir / "trace.h5";
    REQUIRE(run_davn({"ingest", (davn::test::source_dir() / "data/fixtures/ring-small").string(), "-o",
                      trace.string()}).status == 0);
    r = run_davn({"release", released("dataset-v1.h5").string(), "--trace", trace.string(), "-o",
                  (dir / "bag").string(), "--name", "old", "--version", "1.0.0", "--date", "2024-01-01"});
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("it is a dataset-v1, and this build releases dataset-v2 (replay its trace again)"));
    CHECK_FALSE(fs::exists(dir / "bag"));
}
