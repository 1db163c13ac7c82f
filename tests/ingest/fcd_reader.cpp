// SPDX-License-Identifier: MIT
#include "ingest/fcd_reader.hpp"

#include "common/error.hpp"
#include "common/sha256.hpp"
#include "tests/ingest/support.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <zlib.h>

#include <charconv>
#include <cmath>
#include <cstring>

using Catch::Matchers::WithinAbs;
using davn::ingest::FcdOptions;
using davn::ingest::FcdReader;
using davn::test::CollectAll;

namespace {

const std::string head = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                         "<!-- generated on 2026-12-14 01:19:40 by Eclipse SUMO sumo Version 1.15.0\n-->\n"
                         "<fcd-export xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\">\n";
// The head takes lines 1-4; a document's first timestep starts on line 5.

std::string doc(const std::string& body, bool close = true) {
    return head + body + (close ? "</fcd-export>\n" : "");
}

CollectAll read_text(const std::string& text, FcdOptions o = {}) {
    FcdReader r(FcdReader::Text{text}, o);
    CollectAll c;
    r.read(c);
    return c;
}

std::string error_in(const std::filesystem::path& file, FcdOptions o) {
    try {
        FcdReader r(file, o);
        CollectAll c;
        r.read(c);
    } catch (const davn::Error& e) {
        return e.what();
    }
    return "(no error)";
}

// The message of the davn::Error reading `text` from a file named `name`;
// parsed on workers in small chunks too, which must say the same.
std::string error_of(const std::string& text, const std::string& name = "bad.xml", FcdOptions o = {}) {
    davn::test::TempDir dir;
    davn::test::write_file(dir / name, text);
    o.threads = 1;
    const auto once = error_in(dir / name, o);
    o.threads = 3;
    o.chunk_bytes = 4096;
    CHECK(error_in(dir / name, o) == once);
    o.dom = true;  // the message is pugixml's DOM's, whatever the scan saw
    CHECK(error_in(dir / name, o) == once);
    return once;
}

std::string gzip(const std::string& text) {
    z_stream z{};
    REQUIRE(deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) == Z_OK);
    std::string out(deflateBound(&z, text.size()) + 64, '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
    z.avail_in = static_cast<uInt>(text.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    REQUIRE(deflate(&z, Z_FINISH) == Z_STREAM_END);
    out.resize(z.total_out);
    deflateEnd(&z);
    return out;
}

const std::string two_steps =
    "    <timestep time=\"0.00\">\n"
    "        <vehicle id=\"a\" x=\"1.50\" y=\"-2.25\" angle=\"90.00\" type=\"car\" speed=\"10.00\" pos=\"5.10\" "
    "lane=\"e_0\" slope=\"0.00\" acceleration=\"0.50\" leaderID=\"b\" leaderSpeed=\"11.00\" leaderGap=\"20.50\"/>\n"
    "        <vehicle id=\"b\" x=\"3.00\" y=\"4.00\" angle=\"90.00\" type=\"car\" speed=\"11.00\" pos=\"30.00\" "
    "lane=\"e_0\" slope=\"0.00\" acceleration=\"0.00\" leaderID=\"\" leaderSpeed=\"-1\" leaderGap=\"-1\"/>\n"
    "    </timestep>\n"
    "    <timestep time=\"0.40\">\n"
    "        <vehicle id=\"b\" x=\"3.40\" y=\"4.00\" angle=\"90.00\" type=\"car@a\" speed=\"11.00\" pos=\"34.40\" "
    "lane=\"e_1\" slope=\"0.00\" acceleration=\"0.00\" leaderID=\"\" leaderSpeed=\"-1\" leaderGap=\"-1\"/>\n"
    "    </timestep>\n";

} // namespace

TEST_CASE("FCD records become columns in file order", "[ingest][fcd]") {
    const auto text = doc(two_steps);
    FcdReader r(FcdReader::Text{text});
    CollectAll c;
    r.read(c);
    const auto& b = c.all;
    REQUIRE(b.time.size() == 2);
    CHECK_THAT(b.time[1], WithinAbs(0.4, 0.0));  // "0.40" parses to the double nearest 0.4
    REQUIRE(b.count == std::vector<std::uint32_t>{2, 1});
    CHECK(r.vehicle_ids() == std::vector<std::string>{"a", "b"});  // order of first appearance
    CHECK(r.lane_ids() == std::vector<std::string>{"e_0", "e_1"});
    CHECK(b.vehicle == std::vector<std::int32_t>{0, 1, 1});
    CHECK(b.lane == std::vector<std::int32_t>{0, 0, 1});
    // a follows b, named before b's own record; b has no leader (leaderID="").
    CHECK(b.leader == std::vector<std::int32_t>{1, -1, -1});
    CHECK(b.leader_gap[0] == 20.5);
    CHECK(std::isnan(b.leader_gap[1]));   // SUMO's -1 placeholders become NaN
    CHECK(std::isnan(b.leader_speed[2]));
    CHECK(b.x == std::vector<double>{1.5, 3.0, 3.4});
    CHECK(b.y[0] == -2.25);
    CHECK(b.acceleration[0] == 0.5);
    // the bluelight rename "car@a" keeps the base type
    CHECK(r.vehicle_types() == std::vector<std::string>{"car", "car"});
    const auto& s = r.summary();
    CHECK(s.sumo_version == "1.15.0");
    CHECK(s.steps == 2);
    CHECK(s.records == 3);
    CHECK_THAT(s.step_length, WithinAbs(0.4, 1e-12));
    CHECK(s.ignored_attributes == std::vector<std::string>{"slope"});
    CHECK_FALSE(s.truncated);
    CHECK(s.present == (davn::ingest::attr_angle | davn::ingest::attr_type | davn::ingest::attr_pos |
                        davn::ingest::attr_lane | davn::ingest::attr_acceleration | davn::ingest::attr_leader));
}

TEST_CASE("FCD variants real runs write are accepted", "[ingest][fcd]") {
    SECTION("attributes in any order, optional ones absent, extra ones ignored") {
        const auto c = read_text(doc("<timestep time=\"1\">"
                                     "<vehicle speed=\"2\" odometer=\"7\" y=\"1e1\" id=\"v\" x=\"0.125\"/>"
                                     "</timestep>"));
        CHECK(c.all.x[0] == 0.125);
        CHECK(c.all.y[0] == 10.0);  // exponent form takes the from_chars path
        CHECK(std::isnan(c.all.acceleration[0]));
        CHECK(std::isnan(c.all.angle[0]));
        CHECK(c.all.lane[0] == -1);
        CHECK(c.all.leader[0] == -1);
    }
    SECTION("SUMO's no-leader pair without a leaderID is not stored either") {
        const auto c = read_text(doc("<timestep time=\"1\">"
                                     "<vehicle id=\"v\" x=\"0\" y=\"0\" speed=\"2\" leaderGap=\"-1\" leaderSpeed=\"-1\"/>"
                                     "<vehicle id=\"w\" x=\"0\" y=\"0\" speed=\"2\" leaderGap=\"4.5\" leaderSpeed=\"1\"/>"
                                     "</timestep>"));
        CHECK(c.all.leader == std::vector<std::int32_t>{-1, -1});
        CHECK(std::isnan(c.all.leader_gap[0]));
        CHECK(std::isnan(c.all.leader_speed[0]));
        CHECK(c.all.leader_gap[1] == 4.5);  // real numbers stand for themselves
    }
    SECTION("empty self-closing timesteps and a varying vehicle count") {
        const auto c = read_text(doc("<timestep time=\"0.00\"/>\n"
                                     "<timestep time=\"0.10\"><vehicle id=\"a\" x=\"1\" y=\"1\" speed=\"0\"/>"
                                     "<vehicle id=\"b\" x=\"1\" y=\"1\" speed=\"0\"/></timestep>\n"
                                     "<timestep time=\"0.20\"/>\n"
                                     "<timestep time=\"0.30\"><vehicle id=\"b\" x=\"1\" y=\"1\" speed=\"0\"/></timestep>\n"));
        CHECK(c.all.count == std::vector<std::uint32_t>{0, 2, 0, 1});
        CHECK(c.all.vehicle == std::vector<std::int32_t>{0, 1, 1});
    }
    SECTION("a step other than 0.4 s is recorded") {
        const auto text = doc("<timestep time=\"10.0\"/><timestep time=\"10.1\"/><timestep time=\"10.2\"/>");
        FcdReader r(FcdReader::Text{text});
        CollectAll c;
        r.read(c);
        CHECK_THAT(r.summary().step_length, WithinAbs(0.1, 1e-12));
        CHECK(r.summary().uniform_steps);
        CHECK(r.summary().first_time == 10.0);
    }
    SECTION("an FCD without timesteps") {
        const auto text = head + "</fcd-export>";
        FcdReader r(FcdReader::Text{text});
        CollectAll c;
        r.read(c);
        CHECK(r.summary().steps == 0);
        CHECK(std::isnan(r.summary().step_length));
    }
}

TEST_CASE("values round-trip to the printed digits at any precision", "[ingest][fcd]") {
    // Random decimals of 0..12 fraction digits and up to 15 significant
    // digits (the fast path), plus longer ones (the from_chars path): each
    // must parse to exactly what std::from_chars gives.
    davn::test::SplitMix rng{42};
    std::string body = "<timestep time=\"0\">";
    std::vector<std::string> texts;
    for (int i = 0; i < 3000; ++i) {
        const int frac = static_cast<int>(rng.below(13));
        const int whole = static_cast<int>(rng.below(7));
        std::string t = rng.below(4) == 0 ? "-" : "";
        t += std::to_string(rng.below(10));
        for (int k = 0; k < whole; ++k) t += static_cast<char>('0' + rng.below(10));
        if (frac > 0) {
            t += '.';
            for (int k = 0; k < frac + (i % 10 == 0 ? 8 : 0); ++k) t += static_cast<char>('0' + rng.below(10));
        }
        texts.push_back(t);
        body += "<vehicle id=\"v" + std::to_string(i) + "\" x=\"" + t + "\" y=\"0\" speed=\"0\"/>";
    }
    body += "</timestep>";
    const auto c = read_text(doc(body));
    REQUIRE(c.all.x.size() == texts.size());
    for (std::size_t i = 0; i < texts.size(); ++i) {
        double want = 0.0;
        std::from_chars(texts[i].data(), texts[i].data() + texts[i].size(), want);
        INFO(texts[i]);
        CHECK(std::memcmp(&c.all.x[i], &want, sizeof want) == 0);  // bit-identical, -0.0 included
    }
}

TEST_CASE("chunk boundaries do not change the result", "[ingest][fcd]") {
    std::string body;
    for (int t = 0; t < 300; ++t) {
        body += "<timestep time=\"" + std::to_string(t) + "\">\n";
        for (int v = 0; v < (t * 7) % 23; ++v)
            body += "  <vehicle id=\"v" + std::to_string(v) + "\" x=\"" + std::to_string(t) + "." +
                    std::to_string(v) + "\" y=\"1\" speed=\"2\" lane=\"l" + std::to_string(v % 3) + "\"/>\n";
        body += "</timestep>\n";
        if (t % 50 == 0) body += "<timestep time=\"" + std::to_string(t) + ".5\"/>\n";
    }
    FcdOptions small;
    small.chunk_bytes = 4096;  // the minimum: many chunks, and timesteps larger than one
    const auto a = read_text(doc(body));
    const auto b = read_text(doc(body), small);
    CHECK(b.batches > 10);
    CHECK(a.batches < b.batches);
    CHECK(a.all.time == b.all.time);
    CHECK(a.all.count == b.all.count);
    CHECK(a.all.vehicle == b.all.vehicle);
    CHECK(a.all.x == b.all.x);
    CHECK(a.all.lane == b.all.lane);
}

namespace {

// Everything a reader hands out and knows, NaN-aware.
void check_same_reading(const std::filesystem::path& file, FcdOptions a, FcdOptions b) {
    FcdReader ra(file, a), rb(file, b);
    CollectAll ca, cb;
    ra.read(ca);
    rb.read(cb);
    CHECK(ca.batches == cb.batches);
    const auto same = [](const std::vector<double>& x, const std::vector<double>& y) {
        return x.size() == y.size() &&
               std::equal(x.begin(), x.end(), y.begin(), [](double p, double q) {
                   return std::memcmp(&p, &q, sizeof p) == 0;
               });
    };
    CHECK(ca.all.time == cb.all.time);
    CHECK(ca.all.count == cb.all.count);
    CHECK(ca.all.vehicle == cb.all.vehicle);
    CHECK(ca.all.lane == cb.all.lane);
    CHECK(ca.all.leader == cb.all.leader);
    using Column = std::vector<double> davn::ingest::RecordColumns::*;
    for (const Column m : {&davn::ingest::RecordColumns::x, &davn::ingest::RecordColumns::y,
                           &davn::ingest::RecordColumns::speed, &davn::ingest::RecordColumns::angle,
                           &davn::ingest::RecordColumns::pos, &davn::ingest::RecordColumns::acceleration,
                           &davn::ingest::RecordColumns::leader_gap, &davn::ingest::RecordColumns::leader_speed})
        CHECK(same(ca.all.*m, cb.all.*m));
    CHECK(ra.vehicle_ids() == rb.vehicle_ids());
    CHECK(ra.vehicle_types() == rb.vehicle_types());
    CHECK(ra.lane_ids() == rb.lane_ids());
    const auto &sa = ra.summary(), &sb = rb.summary();
    CHECK(sa.sha256 == sb.sha256);
    CHECK(sa.xml_bytes == sb.xml_bytes);
    CHECK(sa.steps == sb.steps);
    CHECK(sa.records == sb.records);
    CHECK(sa.first_time == sb.first_time);
    CHECK(sa.last_time == sb.last_time);
    CHECK(std::memcmp(&sa.step_length, &sb.step_length, sizeof(double)) == 0);
    CHECK(sa.uniform_steps == sb.uniform_steps);
    CHECK(sa.present == sb.present);
    CHECK(sa.ignored_attributes == sb.ignored_attributes);
    CHECK(sa.ignored_elements == sb.ignored_elements);
    CHECK(sa.truncated == sb.truncated);
}

} // namespace

TEST_CASE("chunks parsed on workers and merged in order give what one pass gives", "[ingest][fcd][threads]") {
    davn::test::TempDir dir;
    FcdOptions one;
    one.threads = 1;
    SECTION("the recorded fixtures") {
        for (const char* run : {"ring-small", "ring-collision"}) {
            const auto file = davn::test::source_dir() / "data/fixtures" / run / "fcd.xml.gz";
            for (unsigned threads : {2u, 5u})
                for (std::size_t chunk : {std::size_t{4096}, std::size_t{64} << 10}) {
                    FcdOptions par;
                    par.threads = threads;
                    par.chunk_bytes = chunk;
                    INFO(run << " threads " << threads << " chunk " << chunk);
                    one.chunk_bytes = chunk;
                    check_same_reading(file, one, par);
                }
        }
    }
    SECTION("vehicles first seen as leaders, renamed types, lanes and steps that change, in any chunk") {
        // Vehicles come and go; leaders are named before their own records
        // (often in an earlier chunk), types appear late and carry
        // bluelight suffixes, and one step length differs.
        davn::test::SplitMix rng(7);
        std::string body;
        double t = 0.0;
        for (int step = 0; step < 400; ++step) {
            t += step == 250 ? 0.8 : 0.4;
            char tt[32];
            std::snprintf(tt, sizeof tt, "%.2f", t);
            body += std::string("<timestep time=\"") + tt + "\">\n";
            const auto n = rng.below(12);
            for (std::uint64_t k = 0; k < n; ++k) {
                const auto v = (rng.below(40) + static_cast<std::uint64_t>(step) / 20) % 60;
                if (body.find("id=\"v" + std::to_string(v) + "\" x", body.rfind("<timestep")) != std::string::npos)
                    continue;  // once per step
                body += "  <vehicle id=\"v" + std::to_string(v) + "\" x=\"" + std::to_string(rng.below(1000)) +
                        ".25\" y=\"1\" speed=\"" + std::to_string(rng.below(30)) + "\"";
                if (rng.below(3) != 0) body += " type=\"" + std::string(rng.below(2) ? "car" : "car@v3") + "\"";
                if (rng.below(4) != 0) body += " lane=\"e" + std::to_string(rng.below(7)) + "_0\"";
                if (rng.below(2) != 0)
                    body += " leaderID=\"v" + std::to_string(rng.below(80)) + "\" leaderGap=\"3.5\" leaderSpeed=\"9\"";
                if (rng.below(9) == 0) body += " slope=\"0.00\"";
                body += "/>\n";
            }
            if (step % 97 == 0) body += "  <person id=\"p\"/>\n";
            body += "</timestep>\n";
        }
        davn::test::write_file(dir / "mixed.xml", doc(body));
        for (unsigned threads : {2u, 3u, 8u}) {
            FcdOptions par;
            par.threads = threads;
            par.chunk_bytes = one.chunk_bytes = 4096;
            INFO("threads " << threads);
            check_same_reading(dir / "mixed.xml", one, par);
        }
    }
    SECTION("the first error in the file is the one reported") {
        // 300 timesteps of 2 vehicles in 4096-byte chunks: an error in step
        // 120 and another in step 250 lie in different chunks.
        std::string body;
        for (int step = 0; step < 300; ++step) {
            body += "<timestep time=\"" + std::to_string(step) + "\">\n";
            for (const char* v : {"a", "b"})
                body += std::string("  <vehicle id=\"") + v + "\" x=\"1\" y=\"" +
                        (step == 250 && *v == 'a' ? "oops" : "1") + "\" speed=\"" +
                        (step == 120 && *v == 'b' ? "" : "1") + "\"/>\n";
            body += "</timestep>\n";
        }
        const auto msg = error_of(doc(body), "bad.xml", [] {
            FcdOptions o;
            o.chunk_bytes = 4096;
            return o;
        }());
        CHECK_THAT(msg, Catch::Matchers::StartsWith("cannot parse attribute 'speed' of vehicle 'b' at bad.xml:"));
        // A time that goes back at a chunk's first step is seen at the merge.
        std::string back;
        for (int step = 0; step < 200; ++step) {
            back += "<timestep time=\"" + std::to_string(step == 150 ? 10 : step) + "\">\n";
            back += "  <vehicle id=\"a\" x=\"1\" y=\"1\" speed=\"1\" lane=\"a_long_lane_name_to_fill_chunks\"/>\n";
            back += "</timestep>\n";
        }
        CHECK_THAT(error_of(doc(back), "bad.xml", [] {
                       FcdOptions o;
                       o.chunk_bytes = 4096;
                       return o;
                   }()),
                   Catch::Matchers::StartsWith("cannot accept the timestep t=10 at bad.xml:") &&
                       Catch::Matchers::EndsWith("time does not increase (previous timestep t=149)"));
    }
}

TEST_CASE("the scan of SUMO's layout reads what pugixml's DOM reads", "[ingest][fcd][scan]") {
    davn::test::TempDir dir;
    FcdOptions dom;
    dom.dom = true;
    for (std::size_t chunk : {std::size_t{4096}, std::size_t{512} << 10}) {
        FcdOptions scan;
        dom.chunk_bytes = scan.chunk_bytes = chunk;
        for (const char* run : {"ring-small", "ring-collision"}) {
            INFO(run << " chunk " << chunk);
            check_same_reading(davn::test::source_dir() / "data/fixtures" / run / "fcd.xml.gz", dom, scan);
        }
        // What XML allows and SUMO does not write: the scan reads it or leaves
        // the chunk to the DOM, and either way the reading is the DOM's.
        const std::vector<std::string> variants = {
            "<vehicle id='a' x='1' y='2' speed='3'/>",
            "<vehicle\tid = \"a\"\r\n x=\"1\" y=\"2\" speed=\"3\" />",
            "<vehicle speed=\"3\" y=\"2\" x=\"1\" id=\"a\" slope=\"0\" foo:bar=\"1\" z-z.1=\"\"/>",
            "<vehicle id=\"a\" x=\"1\" y=\"2\" speed=\"3\" x=\"5\"/>",
            "<vehicle id=\"a&lt;\" x=\"1\" y=\"2\" speed=\"3\"/>",
            "<vehicle id=\"a<b\" x=\"1e2\" y=\"-0\" speed=\"3.000000000000000001\"/>",
            "<vehicle id=\"a\" x=\"1\" y=\"2\" speed=\"3\"></vehicle>",
            "<!-- a comment --><vehicle id=\"a\" x=\"1\" y=\"2\" speed=\"3\"/>",
            "text<vehicle id=\"a\" x=\"1\" y=\"2\" speed=\"3\"/><person id=\"p\"/>",
            "<vehicle id=\"\xC3\xA9\" x=\"1\" y=\"2\" speed=\"3\" \xC3\xA9=\"1\"/>",
            "<vehicle id=\"a\" x=\"1\" y=\"2\" speed=\"3\" leaderID=\"\" leaderGap=\"-1\" leaderSpeed=\"-1\"/>",
        };
        for (std::size_t i = 0; i < variants.size(); ++i) {
            std::string body;
            for (int step = 0; step < 60; ++step)
                body += "<timestep time=\"" + std::to_string(step) + ".40\" >\n  " +
                        (step % 7 == 3 ? variants[i] : variants[0]) + "\n</timestep >\n<timestep time=\"" +
                        std::to_string(step) + ".50\"/>\n";
            const auto file = dir / ("v" + std::to_string(i) + ".xml");
            davn::test::write_file(file, doc(body));
            INFO("variant " << i << ": " << variants[i] << " chunk " << chunk);
            check_same_reading(file, dom, scan);
        }
    }
}

TEST_CASE("gzip input is detected by its bytes, not its name", "[ingest][fcd][gzip]") {
    davn::test::TempDir dir;
    const auto text = doc(two_steps);
    davn::test::write_file(dir / "fcd.data", gzip(text));
    davn::test::write_file(dir / "fcd.xml", text);
    FcdReader gz(dir / "fcd.data");
    FcdReader plain(dir / "fcd.xml");
    CollectAll a, b;
    gz.read(a);
    plain.read(b);
    CHECK(gz.summary().gzip);
    CHECK_FALSE(plain.summary().gzip);
    CHECK(a.all.x == b.all.x);
    CHECK(gz.summary().xml_bytes == text.size());
    CHECK(plain.summary().sha256 == davn::sha256_hex(text));
    CHECK(gz.summary().sha256 == davn::sha256_file(dir / "fcd.data"));
}

TEST_CASE("a cut FCD keeps its complete timesteps only when allowed", "[ingest][fcd][bad]") {
    const auto cut = doc(two_steps, false) + "    <timestep time=\"0.80\">\n        <vehicle id=\"a\" x=\"1";
    // Line 5 is the first timestep; the cut text ends on line 13 after the 28
    // characters `        <vehicle id="a" x="1`, so at column 29.
    CHECK(error_of(cut) ==
          "truncated FCD after the last complete timestep t=0.40: bad.xml ends at bad.xml:13:29 without "
          "</fcd-export> (--allow-truncated keeps the complete timesteps)");
    FcdOptions allow;
    allow.allow_truncated = true;
    FcdReader r(FcdReader::Text{cut}, allow);
    CollectAll c;
    r.read(c);
    CHECK(r.summary().truncated);
    CHECK(c.all.time.size() == 2);  // 0.00 and 0.40; 0.80 is incomplete
    CHECK(c.all.vehicle.size() == 3);
    SECTION("cut inside the tag of a timestep") {
        // "<timest" starts no timestep: what is left is dropped, not parsed.
        const auto mid_tag = doc(two_steps, false) + "    <timest";
        FcdReader r3(FcdReader::Text{mid_tag}, allow);
        CollectAll c3;
        r3.read(c3);
        CHECK(c3.all.time.size() == 2);
        CHECK(r3.summary().truncated);
        CHECK_THAT(error_of(mid_tag), Catch::StartsWith("truncated FCD after the last complete timestep t=0.40"));
        // With no timestep before it, the tail holds nothing else.
        CHECK_THAT(error_of("<?xml version=\"1.0\"?>\n<fcd-export>\n    <timest"),
                   Catch::StartsWith("truncated FCD"));
    }
    SECTION("a timestep complete but the root not closed") {
        const auto open = doc(two_steps, false);
        FcdReader r2(FcdReader::Text{open}, allow);
        CollectAll c2;
        r2.read(c2);
        CHECK(c2.all.time.size() == 2);
        CHECK(r2.summary().truncated);
    }
}

TEST_CASE("every class of bad FCD gets a message naming its place", "[ingest][fcd][bad]") {
    SECTION("malformed XML") {
        // line 6: 16 spaces then `<vehicle id="a" x=1/>`; pugixml stops at the
        // unquoted value, the 35th character
        CHECK(error_of(doc("<timestep time=\"0\">\n                <vehicle id=\"a\" x=1/>\n</timestep>\n")) ==
              "cannot parse XML at bad.xml:6:35: error parsing element attribute");
    }
    SECTION("wrong root element") {
        CHECK(error_of("<?xml version=\"1.0\"?>\n<routes>\n</routes>\n") ==
              "cannot read bad.xml as FCD: wrong root element <routes> at bad.xml:2:1 (expected <fcd-export>)");
    }
    SECTION("empty file") {
        CHECK(error_of("") == "cannot read bad.xml as FCD: empty file");
        CHECK(error_of("\n  \n") == "cannot read bad.xml as FCD: empty file (only white space)");
    }
    SECTION("time not increasing") {
        // the second timestep starts line 6 column 1
        CHECK(error_of(doc("<timestep time=\"3.20\"/>\n<timestep time=\"3.20\"/>\n")) ==
              "cannot accept the timestep t=3.20 at bad.xml:6:1: time does not increase (previous timestep t=3.20)");
    }
    SECTION("the same vehicle twice in one timestep") {
        // line 7: the second record of "a", indented by 2
        CHECK(error_of(doc("<timestep time=\"1\">\n  <vehicle id=\"a\" x=\"1\" y=\"1\" speed=\"1\"/>\n"
                           "  <vehicle id=\"a\" x=\"2\" y=\"1\" speed=\"1\"/>\n</timestep>\n")) ==
              "cannot accept vehicle 'a' at bad.xml:7:3: it appears twice in the timestep t=1");
    }
    SECTION("a numeric attribute that is not a finite number") {
        // line 6 `  <vehicle id="v12" x="1" y="1" speed="abc"/>`: the value of
        // speed starts at column 40, that of x at column 24
        CHECK(error_of(doc("<timestep time=\"1\">\n  <vehicle id=\"v12\" x=\"1\" y=\"1\" speed=\"abc\"/>\n</timestep>\n")) ==
              "cannot parse attribute 'speed' of vehicle 'v12' at bad.xml:6:40: 'abc' is not a number");
        CHECK(error_of(doc("<timestep time=\"1\">\n  <vehicle id=\"v12\" x=\"inf\" y=\"1\" speed=\"1\"/>\n</timestep>\n")) ==
              "cannot parse attribute 'x' of vehicle 'v12' at bad.xml:6:24: 'inf' is not a finite number");
        CHECK(error_of(doc("<timestep time=\"nan\"/>\n")) ==
              "cannot parse attribute 'time' of timestep at bad.xml:5:17: 'nan' is not a finite number");
    }
    SECTION("a required attribute missing") {
        CHECK(error_of(doc("<timestep time=\"1\">\n  <vehicle id=\"v\" x=\"1\" speed=\"1\"/>\n</timestep>\n")) ==
              "cannot find attribute 'y' of vehicle 'v' at bad.xml:6:3");
    }
    SECTION("corrupt gzip data") {
        auto gz = gzip(doc(two_steps));
        gz[gz.size() / 2] = static_cast<char>(gz[gz.size() / 2] ^ 0x55);
        gz[gz.size() / 2 + 1] = static_cast<char>(gz[gz.size() / 2 + 1] ^ 0x55);
        const auto msg = error_of(gz, "bad.xml.gz");
        CHECK_THAT(msg, Catch::Matchers::StartsWith("cannot decompress bad.xml.gz: corrupt gzip data at compressed "
                                                    "byte offset "));
    }
    SECTION("corrupt gzip data that first reaches the parser as garbage XML") {
        // The SUMO fixture with byte 100000 flipped: inflate yields bad text
        // (the parser fails at line 3024) long before the CRC at the end shows
        // the fault; the message must name the gzip fault, not the XML.
        auto gz = davn::test::read_file(davn::test::source_dir() / "data/fixtures/ring-small/fcd.xml.gz");
        gz[100000] = static_cast<char>(gz[100000] ^ 0xff);
        const auto msg = error_of(gz, "bad.xml.gz");
        CHECK_THAT(msg, Catch::Matchers::StartsWith("cannot decompress bad.xml.gz: corrupt gzip data at compressed "
                                                    "byte offset "));
    }
    SECTION("a gzip file cut short is a cut FCD") {
        std::string body;
        for (int t = 0; t < 2000; ++t)
            body += "<timestep time=\"" + std::to_string(t) + "\"><vehicle id=\"v\" x=\"" + std::to_string(t * 7 % 1000) +
                    "\" y=\"0\" speed=\"1\"/></timestep>\n";
        const auto gz = gzip(doc(body));
        CHECK_THAT(error_of(gz.substr(0, gz.size() * 3 / 4), "cut.xml.gz"),
                   Catch::Matchers::StartsWith("truncated FCD after the last complete timestep t="));
    }
}
