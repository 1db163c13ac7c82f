// SPDX-License-Identifier: MIT
#include "formats/trace.hpp"

#include "common/error.hpp"
#include "common/sha256.hpp"
#include "formats/h5.hpp"
#include "formats/hash.hpp"
#include "formats/layout.hpp"
#include "formats/validate.hpp"
#include "formats/dump.hpp"
#include "pipeline/ingest.hpp"
#include "tests/ingest/support.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <zlib.h>

#include <chrono>
#include <fstream>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <thread>
#include <tuple>

namespace fs = std::filesystem;
using davn::test::read_file;
using davn::test::run_davn;
using davn::test::TempDir;
using davn::test::write_file;

namespace {

fs::path fixture(const std::string& name) { return davn::test::source_dir() / "data" / "fixtures" / name; }

std::string gunzip(const fs::path& path) {
    gzFile f = gzopen(path.c_str(), "rb");
    REQUIRE(f != nullptr);
    std::string out;
    char buf[1 << 16];
    int n = 0;
    while ((n = gzread(f, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
    gzclose(f);
    return out;
}

// Compares `actual` with the approved dump; DAVN_UPDATE_GOLDEN=1 rewrites it.
void check_golden(const std::string& actual, const std::string& name) {
    const auto path = davn::test::source_dir() / "tests" / "formats" / "golden" / name;
    if (const char* u = std::getenv("DAVN_UPDATE_GOLDEN"); u && std::string(u) == "1") {
        fs::create_directories(path.parent_path());
        write_file(path, actual);
    }
    REQUIRE(fs::exists(path));
    const auto approved = read_file(path);
    if (approved != actual) {
        // Show the first differing line rather than two huge strings.
        std::istringstream a(approved), b(actual);
        std::string la, lb;
        int line = 0;
        while (true) {
            ++line;
            const bool ga = static_cast<bool>(std::getline(a, la));
            const bool gb = static_cast<bool>(std::getline(b, lb));
            if (!ga && !gb) break;
            if (la != lb || ga != gb) {
                INFO("golden " << name << " line " << line << "\n  approved: " << la << "\n  actual:   " << lb);
                CHECK(false);
                return;
            }
        }
    }
    CHECK(approved == actual);
}

// Every record of every vehicle, by id: (time, x, y, speed, lane, leader, gap, leader speed).
using Track = std::vector<std::tuple<double, double, double, double, std::string, std::string, double, double>>;
std::map<std::string, Track> tracks(const fs::path& trace) {
    davn::formats::TraceReader r(trace);
    davn::formats::TraceRecords rec;
    r.read_steps(0, r.step_count(), rec);
    std::map<std::string, Track> out;
    for (std::size_t s = 0; s < rec.steps(); ++s) {
        for (auto i = rec.offset[s]; i < rec.offset[s + 1]; ++i) {
            const auto& id = r.tables().vehicle_id[rec.vehicle[i]];
            out[id].emplace_back(r.tables().time[s], rec.x[i], rec.y[i], rec.speed[i],
                                 rec.lane[i] < 0 ? "" : r.tables().lane_id[rec.lane[i]],
                                 rec.leader[i] < 0 ? "" : r.tables().vehicle_id[rec.leader[i]],
                                 std::isnan(rec.leader_gap[i]) ? -999.0 : rec.leader_gap[i],
                                 std::isnan(rec.leader_speed[i]) ? -999.0 : rec.leader_speed[i]);
        }
    }
    return out;
}

// The FCD with the vehicle lines of each timestep shuffled (SplitMix64 seed).
std::string shuffle_vehicles(const std::string& fcd, std::uint64_t seed) {
    davn::test::SplitMix rng{seed};
    std::istringstream in(fcd);
    std::string line, out;
    std::vector<std::string> block;
    auto flush = [&] {
        for (std::size_t i = block.size(); i > 1; --i) std::swap(block[i - 1], block[rng.below(i)]);
        for (const auto& l : block) out += l + "\n";
        block.clear();
    };
    while (std::getline(in, line)) {
        if (line.find("<vehicle ") != std::string::npos) {
            block.push_back(line);
            continue;
        }
        flush();
        out += line + "\n";
    }
    flush();
    return out;
}

} // namespace

TEST_CASE("ingesting the SUMO fixtures gives the approved traces", "[ingest][trace][golden]") {
    for (const std::string name : {"ring-small", "ring-collision"}) {
        TempDir dir;
        const auto out = dir / "trace.h5";
        const auto r = run_davn({"ingest", fixture(name).string(), "-o", out.string()});
        INFO(r.err);
        REQUIRE(r.status == 0);
        check_golden(davn::formats::dump_h5(out), name + ".dump");
    }
}

TEST_CASE("a trace conforms to its layout and carries its content hash", "[ingest][trace]") {
    TempDir dir;
    const auto out = dir / "trace.h5";
    davn::pipeline::IngestOptions o = davn::pipeline::ingest_options_for_run(fixture("ring-collision"));
    o.output = out;
    const auto res = davn::pipeline::ingest_trace(o);
    const auto file = davn::formats::h5::File::open(out);
    CHECK(davn::formats::check_layout(file).empty());
    const auto& schema = davn::formats::layout(davn::formats::trace_layout);
    // The hash computed while writing equals the one computed from the finished file.
    CHECK(file.root().attr_string("content_hash") == davn::formats::h5::content_hash(file, schema.provenance_attributes));
    CHECK(res.content_hash == file.root().attr_string("content_hash"));
    // Storage choices do not change the content hash.
    davn::pipeline::IngestOptions z = o;
    z.output = dir / "gzip.h5";
    z.storage.gzip_level = 1;
    z.storage.shuffle = true;
    z.storage.chunk = 1000;
    CHECK(davn::pipeline::ingest_trace(z).content_hash == res.content_hash);
    CHECK(read_file(z.output) != read_file(out));
}

TEST_CASE("the same input gives the same bytes", "[ingest][trace]") {
    TempDir dir;
    const auto a = dir / "a.h5", b = dir / "b.h5";
    REQUIRE(run_davn({"ingest", fixture("ring-small").string(), "-o", a.string()}).status == 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // HDF5 timestamps have 1 s resolution
    REQUIRE(run_davn({"ingest", fixture("ring-small").string(), "-o", b.string()}).status == 0);
    CHECK(read_file(a) == read_file(b));
}

TEST_CASE("shuffling vehicles inside a timestep gives the same trace per vehicle", "[ingest][trace][property]") {
    TempDir dir;
    const auto fcd = gunzip(fixture("ring-collision") / "fcd.xml.gz");
    write_file(dir / "fcd.xml", fcd);
    REQUIRE(run_davn({"ingest", (dir / "fcd.xml").string(), "-o", (dir / "base.h5").string()}).status == 0);
    const auto base = tracks(dir / "base.h5");
    REQUIRE(base.size() == 40);  // the fixture's 40 vehicles (its manifest)
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
        const auto shuffled = shuffle_vehicles(fcd, seed);
        REQUIRE(shuffled != fcd);
        write_file(dir / "shuffled.xml", shuffled);
        std::string name = "s";  // built stepwise: GCC 12 warns falsely on "s" + ... + ".h5"
        name += std::to_string(seed);
        name += ".h5";
        const auto out = dir / name;
        REQUIRE(run_davn({"ingest", (dir / "shuffled.xml").string(), "-o", out.string()}).status == 0);
        CHECK(tracks(out) == base);
    }
}

TEST_CASE("the trace reader streams steps into reused buffers", "[ingest][trace]") {
    TempDir dir;
    const auto out = dir / "trace.h5";
    REQUIRE(run_davn({"ingest", fixture("ring-collision").string(), "-o", out.string()}).status == 0);
    davn::formats::TraceReader r(out);
    CHECK(r.step_count() == 100);    // the fixture manifest's timesteps
    CHECK(r.record_count() == 4000);  // and records
    CHECK_THAT(r.info().step_length, Catch::Matchers::WithinAbs(0.4, 1e-12));
    CHECK(r.tables().collisions.size() == 4);  // <collision> rows of its collisions.xml
    for (std::size_t k = 0; k < r.tables().collisions.size(); ++k) {
        REQUIRE(r.tables().collisions.step[k] >= 0);
        CHECK(r.tables().time[static_cast<std::size_t>(r.tables().collisions.step[k])] == r.tables().collisions.time[k]);
    }
    davn::formats::TraceRecords whole, part;
    davn::ingest::RecordSelection some{};
    some.x = some.leader = true;
    r.read_steps(0, r.step_count(), whole, some);
    CHECK(whole.angle.empty());  // not asked for
    CHECK(whole.x.size() == 4000);
    std::vector<double> x;
    std::vector<std::int32_t> leader;
    for (std::uint64_t s = 0; s < r.step_count(); s += 7) {
        const auto n = std::min<std::uint64_t>(7, r.step_count() - s);
        r.read_steps(s, n, part, some);
        CHECK(part.steps() == n);
        CHECK(part.first_step == s);
        x.insert(x.end(), part.x.begin(), part.x.end());
        leader.insert(leader.end(), part.leader.begin(), part.leader.end());
    }
    CHECK(x == whole.x);
    CHECK(leader == whole.leader);
    CHECK_THROWS_AS(r.read_steps(99, 2, part), davn::Error);
}

TEST_CASE("bad input fails with exit 1 and leaves no output", "[ingest][trace][bad]") {
    TempDir dir;
    const auto out = dir / "trace.h5";
    auto check_fails = [&](const std::vector<std::string>& args, const std::string& message) {
        auto a = args;
        a.insert(a.begin(), "ingest");
        a.push_back("-o");
        a.push_back(out.string());
        const auto r = run_davn(a);
        INFO(r.err);
        CHECK(r.status == 1);
        CHECK(r.err.find("davn: error: " + message + "\n") != std::string::npos);
        CHECK_FALSE(fs::exists(out));
        for (const auto& e : fs::directory_iterator(dir.path()))  // no temporary left behind either
            CHECK_THAT(e.path().filename().string(), !Catch::Contains(".tmp-"));
    };
    const std::string fcd = "<fcd-export>\n<timestep time=\"0.00\">\n"
                            "<vehicle id=\"a\" x=\"1\" y=\"1\" speed=\"1\"/>\n</timestep>\n</fcd-export>\n";
    write_file(dir / "fcd.xml", fcd);
    write_file(dir / "cut.xml", fcd.substr(0, fcd.size() - 20));
    write_file(dir / "col.xml", "<collisions>\n  <collision time=\"0.00\" collider=\"a\" victim=\"zz\"/>\n</collisions>\n");
    write_file(dir / "broken.xml", "<fcd-export>\n<timestep time=\"0.00\"><vehicle id=\"a\" x=\"1\"\n</fcd-export>\n");
    // the start tag on line 2 (43 characters) is still open where the parsed
    // part ends, at the newline in column 44
    check_fails({(dir / "broken.xml").string()}, "cannot parse XML at broken.xml:2:44: error parsing start element tag");
    // the cut file ends on line 4 after "</time" (6 characters)
    check_fails({(dir / "cut.xml").string()},
                "truncated FCD before the first complete timestep: cut.xml ends at cut.xml:4:7 without </fcd-export>");
    check_fails({(dir / "fcd.xml").string(), "--collisions", (dir / "col.xml").string()},
                "cannot resolve victim 'zz' of the collision at col.xml:2:3: fcd.xml never lists that vehicle");
    write_file(dir / "order.xml", "<collisions>\n  <collision time=\"0.40\" collider=\"a\" victim=\"a\"/>\n"
                                  "  <collision time=\"0.00\" collider=\"a\" victim=\"a\"/>\n</collisions>\n");
    check_fails({(dir / "fcd.xml").string(), "--collisions", (dir / "order.xml").string()},
                "cannot use the collision at order.xml:3:3: its time 0 is before the previous collision's 0.4");
    // More than white space after a self-closed root, past the first read buffer.
    write_file(dir / "self.xml", "<fcd-export/>" + std::string(600 << 10, ' ') + "junk\n");
    check_fails({(dir / "self.xml").string()},
                "cannot parse XML at self.xml:1:614414: content after the root element");
    // No timestep boundary at all: refused once the buffer bound is reached, not held whole.
    {
        std::string big = "<fcd-export>\n";
        const std::string line = "<vehicle id=\"v\" x=\"1.00\" y=\"2.00\" speed=\"3.00\"/>\n";
        while (big.size() < (70u << 20)) big += line;
        write_file(dir / "flat.xml", big + "</fcd-export>\n");
    }
    check_fails({(dir / "flat.xml").string()},
                "cannot read flat.xml as FCD: no timestep boundary within 64 MiB from flat.xml:1:13");

    SECTION("--allow-truncated keeps the complete timesteps and says so") {
        write_file(dir / "cut2.xml", fcd.substr(0, fcd.size() - 14));  // ends inside "</fcd-export>"
        const auto r = run_davn({"ingest", (dir / "cut2.xml").string(), "--allow-truncated", "-o", out.string()});
        INFO(r.err);
        REQUIRE(r.status == 0);
        davn::formats::TraceReader t(out);
        CHECK(t.info().truncated);
        CHECK(t.step_count() == 1);
    }
    SECTION("a run whose manifest does not say ok is refused") {
        const auto run = dir / "run";
        fs::copy(fixture("ring-small"), run, fs::copy_options::recursive);
        auto m = read_file(run / "manifest.json");
        const auto at = m.find("\"status\": \"ok\"");
        REQUIRE(at != std::string::npos);
        m = m.substr(0, at) + "\"status\": \"failed\"" + m.substr(at + 14);
        write_file(run / "manifest.json", m);
        const auto r = run_davn({"ingest", run.string(), "-o", out.string()});
        CHECK(r.status == 1);
        CHECK_FALSE(fs::exists(out));
    }
}

TEST_CASE("ingest without emergency types warns that blocking will be zero", "[ingest][trace]") {
    TempDir dir;
    write_file(dir / "fcd.xml", "<fcd-export>\n<timestep time=\"0.00\">\n"
                                "<vehicle id=\"a\" x=\"1\" y=\"1\" speed=\"1\" type=\"car\"/>\n"
                                "<vehicle id=\"b\" x=\"2\" y=\"1\" speed=\"1\" type=\"Ambulance@a\"/>\n"
                                "</timestep>\n</fcd-export>\n");
    auto r = run_davn({"ingest", (dir / "fcd.xml").string(), "-o", (dir / "a.h5").string()});
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Catch::Contains("warning: no emergency vehicle types given (--emergency-type): blocking times "
                                      "will be 0 in datasets made from this trace; the FCD's vehicle types are "
                                      "Ambulance, car; Ambulance looks like emergency vehicles "
                                      "(--emergency-type Ambulance)"));
    r = run_davn({"ingest", (dir / "fcd.xml").string(), "--emergency-type", "Ambulance", "-o", (dir / "b.h5").string()});
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, !Catch::Contains("emergency vehicle types"));
    // A run folder brings its types (vClass="emergency" in its vType file): no warning.
    r = run_davn({"ingest", fixture("ring-small").string(), "-o", (dir / "c.h5").string()});
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, !Catch::Contains("warning"));
}

TEST_CASE("ingest of an FCD without leader attributes warns, once, that risky and blocking times will be NaN",
          "[ingest][trace]") {
    TempDir dir;
    write_file(dir / "fcd.xml", "<fcd-export>\n<timestep time=\"0.00\">\n"
                                "<vehicle id=\"a\" x=\"1\" y=\"1\" speed=\"1\"/>\n"
                                "<vehicle id=\"b\" x=\"2\" y=\"1\" speed=\"1\"/>\n"
                                "</timestep>\n</fcd-export>\n");
    auto r = run_davn({"ingest", (dir / "fcd.xml").string(), "-o", (dir / "a.h5").string()});
    REQUIRE(r.status == 0);
    const std::string said = "warning: the FCD has no leader attributes (leaderID, leaderSpeed, leaderGap): risky and "
                             "blocking times will be NaN in datasets made from this trace; SUMO writes them with "
                             "--fcd-output.max-leader-distance DIST\n";
    CHECK_THAT(r.err, Catch::Contains(said));
    CHECK(r.err.find("leader attributes") == r.err.rfind("leader attributes"));
    // The fixtures' FCD has them (davn traffic asks SUMO for leaders within 100 m).
    r = run_davn({"ingest", (fixture("ring-small") / "fcd.xml.gz").string(), "-o", (dir / "b.h5").string()});
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, !Catch::Contains("leader"));
}

TEST_CASE("a trace proves its content when opened and its records when read", "[ingest][trace][integrity]") {
    TempDir dir;
    const auto trace = dir / "trace.h5";
    REQUIRE(run_davn({"ingest", fixture("ring-collision").string(), "-o", trace.string()}).status == 0);
    namespace h5 = davn::formats::h5;
    h5::Dataset::ChunkExtent chunk{};
    {
        const auto x = h5::File::open(trace).root().open_dataset("/records/x");
        // The digest the writer stored is the digest of the values.
        const auto bytes = x.read_bytes();
        CHECK(x.attr_string(h5::digest_attribute) ==
              davn::sha256_hex(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size())));
        chunk = x.chunk_extents().at(0);
    }

    SECTION("a changed digest or attribute is refused at opening") {
        {
            auto f = h5::File::open_for_update(trace);
            f.root().open_dataset("/records/x").set_attr(h5::digest_attribute, std::string(64, '0'));
            f.close();
        }
        CHECK_THROWS_WITH(davn::formats::TraceReader(trace),
                          Catch::Contains("its content does not match its content hash"));
        const auto r = run_davn({"replay", trace.string(), "-o", (dir / "d.h5").string(), "-q"});
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains("davn: error: cannot read '" + trace.string() + "': its content does not "
                                          "match its content hash"));
    }
    SECTION("a damaged record chunk is refused when read") {
        {
            std::fstream f(trace, std::ios::in | std::ios::out | std::ios::binary);
            f.seekp(static_cast<std::streamoff>(chunk.offset + 100));
            f.put('\x7f');
        }
        const auto r = run_davn({"replay", trace.string(), "-o", (dir / "d.h5").string(), "-q"});
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains("trace.h5:/records/x") && Catch::Contains("Fletcher32"));
        CHECK_FALSE(fs::exists(dir / "d.h5"));
    }
}
