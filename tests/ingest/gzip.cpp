// SPDX-License-Identifier: MIT
// Writing gzip files (libdeflate members), reading them back (ISA-L), and
// the queue that hands SUMO's FCD to a parser as it arrives: each checked
// against zlib and gzip(1), independent implementations.
#include "common/error.hpp"
#include "common/sha256.hpp"
#include "ingest/gzip.hpp"
#include "ingest/source.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <future>
#include <random>
#include <thread>

namespace fs = std::filesystem;
using davn::test::read_file;

namespace {

// FCD-like text of about `n` bytes: compressible, but not trivially.
std::string fcd_like(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1000.0);
    std::string s;
    while (s.size() < n) {
        char line[128];
        std::snprintf(line, sizeof line, "<vehicle id=\"v%u\" x=\"%.2f\" y=\"%.2f\" speed=\"%.2f\"/>\n",
                      static_cast<unsigned>(rng() % 300), u(rng), u(rng), u(rng) / 30);
        s += line;
    }
    return s;
}

std::string read_all(davn::ingest::ByteSource& in, std::size_t step) {
    std::string out, buf(step, '\0');
    while (const auto n = in.read(buf.data(), buf.size())) out.append(buf.data(), n);
    return out;
}

} // namespace

TEST_CASE("GzipWriter writes members that gzip, zlib and ByteStream read as the input", "[ingest][gzip]") {
    davn::test::TempDir tmp("davn-gzip");
    const auto text = fcd_like(300'000, 1);
    const auto path = tmp / "f.xml.gz";
    {
        davn::ingest::GzipWriter w(path, {3, 10'000});  // 31 members
        // Written in uneven pieces: the file depends only on the bytes.
        for (std::size_t at = 0, k = 1; at < text.size(); at += k, k = k * 7 % 9973 + 1)
            w.write(std::string_view(text).substr(at, k));
        w.finish();
        CHECK(w.input_bytes() == text.size());
        CHECK(w.file_bytes() == fs::file_size(path));
        CHECK(w.sha256() == davn::sha256_file(path));
    }
    const auto gz = read_file(path);
    CHECK(gz.size() < text.size() / 2);
    CHECK(davn::test::gunzip(gz) == text);  // zlib, member after member
    CHECK(std::system(("gzip -t '" + path.string() + "'").c_str()) == 0);
    davn::test::write_file(tmp / "f.xml", text);
    CHECK(std::system(("zcat '" + path.string() + "' | cmp -s - '" + (tmp / "f.xml").string() + "'").c_str()) == 0);
    for (bool prefetch : {false, true}) {
        davn::ingest::ByteStream in(path, prefetch);
        CHECK(read_all(in, 4096) == text);
        CHECK(in.gzip());
        CHECK_FALSE(in.gzip_truncated());
        CHECK(in.sha256() == davn::sha256_file(path));
    }

    SECTION("the same bytes give the same file") {
        davn::ingest::GzipWriter w(tmp / "g.xml.gz", {3, 10'000});
        w.write(text);
        w.finish();
        CHECK(read_file(tmp / "g.xml.gz") == gz);
    }
    SECTION("a file cut between or inside members reads as truncated") {
        for (const std::size_t cut : {gz.size() / 2, gz.size() - 3}) {
            davn::test::write_file(tmp / "cut.gz", gz.substr(0, cut));
            davn::ingest::ByteStream in(tmp / "cut.gz", false);
            const auto got = read_all(in, 4096);
            CHECK(in.gzip_truncated());
            CHECK(text.starts_with(got));
        }
    }
}

TEST_CASE("GzipWriter makes a valid file of nothing and names the file it cannot write", "[ingest][gzip][errors]") {
    davn::test::TempDir tmp("davn-gzip");
    {
        davn::ingest::GzipWriter w(tmp / "empty.gz");
        w.finish();
    }
    CHECK(std::system(("gzip -t '" + (tmp / "empty.gz").string() + "'").c_str()) == 0);
    CHECK(davn::test::gunzip(read_file(tmp / "empty.gz")).empty());
    // /dev/full fails every write with ENOSPC, as a full disk does.
    davn::ingest::GzipWriter full("/dev/full", {3, 1000});
    full.write(fcd_like(5000, 2));  // never throws: the caller goes on draining its input
    CHECK_THROWS_MATCHES(full.finish(), davn::Error,
                         Catch::Message("cannot write '/dev/full': No space left on device"));
    CHECK_THROWS_WITH(davn::ingest::GzipWriter(tmp / "no" / "such.gz"),
                      Catch::StartsWith("cannot create '" + (tmp / "no" / "such.gz").string() + "'"));
}

TEST_CASE("ByteQueue hands bytes from one thread to another in order, bounded", "[ingest][gzip]") {
    const auto text = fcd_like(200'000, 3);
    SECTION("all of it, through a queue far smaller than the text") {
        auto q = std::make_shared<davn::ingest::ByteQueue>(777);
        std::thread producer([&] {
            for (std::size_t at = 0, k = 1; at < text.size(); at += k, k = k * 5 % 3001 + 1)
                q->push(std::string_view(text).substr(at, k));
            q->close({true, "abc", 42});
        });
        const auto got = read_all(*q, 1000);
        producer.join();
        CHECK(got == text);
        CHECK(q->gzip());
        CHECK(q->sha256() == "abc");
        CHECK(q->file_bytes() == 42);
    }
    SECTION("an abort reaches the reader as an error") {
        davn::ingest::ByteQueue q(100);
        q.push("<fcd-export>");
        q.abort("sumo wrote no FCD");
        std::string buf(64, '\0');
        CHECK(q.read(buf.data(), buf.size()) == 12);
        CHECK_THROWS_WITH(q.read(buf.data(), buf.size()), "sumo wrote no FCD");
    }
    SECTION("a reader that gives up no longer holds the writer") {
        davn::ingest::ByteQueue q(100);
        auto pushed = std::async(std::launch::async, [&] { q.push(text); });  // fills the queue, then waits
        CHECK(pushed.wait_for(std::chrono::milliseconds(200)) == std::future_status::timeout);
        q.give_up();
        CHECK(pushed.wait_for(std::chrono::seconds(10)) == std::future_status::ready);
    }
}
