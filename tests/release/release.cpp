// SPDX-License-Identifier: MIT
// davn release and davn verify end to end, over a sweep of real SUMO runs of
// 20 simulated seconds (one run, one trace, two datasets).
#include "common/sha256.hpp"
#include "formats/dataset.hpp"
#include "formats/h5.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <regex>
#include <set>

namespace fs = std::filesystem;
using davn::test::read_file;
using davn::test::run;
using davn::test::run_davn;
using davn::test::TempDir;
using davn::test::write_file;
using json = nlohmann::json;

namespace {

// A sweep made once per test process, kept until it ends.
const fs::path& sweep() {
    static TempDir dir("davn-release-sweep");
    static const fs::path out = [] {
        write_file(dir / "s.toml", davn::test::short_sweep_text(R"("uav.range_m" = [400, 450])"));
        const auto r = run_davn({"sweep", (dir / "s.toml").string(), "-o", (dir / "out").string(), "-j", "2"});
        if (r.status != 0) FAIL("the sweep failed: " << r.err);
        return dir / "out";
    }();
    return out;
}

davn::test::RunResult release(const fs::path& bag, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"release", (sweep() / "index.json").string(), "-o", bag.string(), "--name",
                                  "davn-test", "--version", "1.0.0", "--date", "2026-12-01"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_davn(args);
}

// A bag made once per test process; tests change copies of it.
const fs::path& pristine() {
    static TempDir dir("davn-release-bag");
    static const fs::path bag = [] {
        const auto r = release(dir / "bag");
        if (r.status != 0) FAIL("the release failed: " << r.err);
        return dir / "bag";
    }();
    return bag;
}

fs::path copy_of_bag(const TempDir& dir) {
    const auto to = dir / "bag";
    fs::copy(pristine(), to, fs::copy_options::recursive);
    return to;
}

// Every file below `root`, relative, sorted, with its bytes.
std::map<std::string, std::string> tree(const fs::path& root) {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
        if (e.is_regular_file()) out[fs::relative(e.path(), root).string()] = read_file(e.path());
    }
    return out;
}

// Rewrites the manifests as a careful forger would, so that only the
// semantic checks can catch a change.
void reseal(const fs::path& bag) {
    std::string manifest;
    for (const auto& [path, bytes] : tree(bag / "data")) {
        manifest += fmt::format("{}  data/{}\n", davn::sha256_hex(bytes), path);
    }
    write_file(bag / "manifest-sha256.txt", manifest);
    std::uintmax_t size = 0, files = 0;
    for (const auto& [path, content] : tree(bag / "data")) {
        size += content.size();
        ++files;
    }
    auto info = read_file(bag / "bag-info.txt");
    info = std::regex_replace(info, std::regex("Payload-Oxum: [0-9.]+"), fmt::format("Payload-Oxum: {}.{}", size, files));
    write_file(bag / "bag-info.txt", info);
    std::string tags;
    for (const auto& [path, bytes] : tree(bag)) {
        if (path.rfind("data/", 0) == 0 || path == "tagmanifest-sha256.txt") continue;
        tags += fmt::format("{}  {}\n", davn::sha256_hex(bytes), path);
    }
    write_file(bag / "tagmanifest-sha256.txt", tags);
}

void flip_byte(const fs::path& file, std::uintmax_t at) {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(static_cast<std::streamoff>(at));
    char c = 0;
    f.read(&c, 1);
    c = static_cast<char>(c ^ 0x20);
    f.seekp(static_cast<std::streamoff>(at));
    f.write(&c, 1);
}

davn::test::RunResult verify(const fs::path& bag, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"verify", bag.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_davn(args);
}

// The status verify gave `file` on a line of its own.
std::string status_of(const std::string& out, const std::string& file) {
    std::istringstream in(out);
    std::string line, found;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string status, what;
        words >> status >> what;
        if (!what.empty() && what.back() == ':') what.pop_back();
        if (what == file && (found.empty() || found == "ok")) found = status;
    }
    return found;
}

} // namespace

TEST_CASE("a release is a BagIt bag that verifies and that sha256sum checks", "[release]") {
    const auto& bag = pristine();
    const auto index = json::parse(read_file(sweep() / "index.json"));
    // Readable names for the datasets, the trace and the run.
    for (const char* f : {"bagit.txt", "bag-info.txt", "manifest-sha256.txt", "tagmanifest-sha256.txt", "README.md",
                          "CITATION.cff", "datacite.json", "provenance.json", "croissant.json", "data/release.json",
                          "data/datasets/d010-s3-range_m400.h5", "data/datasets/d010-s3-range_m450.h5",
                          "data/configs/d010-s3-range_m400.toml", "data/traces/d010-s3.h5",
                          "data/runs/d010-s3/manifest.json", "data/runs/d010-s3/fcd.xml.gz",
                          "data/runs/d010-s3/scenario/vtypes.add.xml", "data/sweep/s.toml",
                          "data/sweep/report.toml", "data/sweep/index.json"}) {
        CHECK(fs::is_regular_file(bag / f));
    }
    CHECK(read_file(bag / "bagit.txt") == "BagIt-Version: 1.0\nTag-File-Character-Encoding: UTF-8\n");
    const auto info = read_file(bag / "bag-info.txt");
    CHECK_THAT(info, Catch::Contains("Bagging-Date: 2026-12-01\n"));
    // Payload-Oxum: the payload's bytes and files, counted here.
    std::uintmax_t bytes = 0, files = 0;
    for (const auto& [path, content] : tree(bag / "data")) {
        bytes += content.size();
        ++files;
    }
    CHECK_THAT(info, Catch::Contains(fmt::format("Payload-Oxum: {}.{}\n", bytes, files)));
    // The release record keeps each dataset's key in the sweep's index.
    const auto rec = json::parse(read_file(bag / "data/release.json"));
    std::set<std::string> keys, index_keys;
    for (const auto& d : rec["datasets"]) keys.insert(d["key"].get<std::string>());
    for (const auto& d : index["datasets"]) index_keys.insert(d["key"].get<std::string>());
    CHECK(keys == index_keys);

    SECTION("sha256sum -c checks both manifests from the bag's root") {
        for (const char* m : {"manifest-sha256.txt", "tagmanifest-sha256.txt"}) {
            const auto r = run("/bin/sh", {"-c", fmt::format("cd '{}' && sha256sum -c {}", bag.string(), m)});
            INFO(r.out << r.err);
            CHECK(r.status == 0);
            CHECK_THAT(r.out, !Catch::Contains("FAILED"));
        }
        const auto manifest = read_file(bag / "manifest-sha256.txt");
        CHECK(std::count(manifest.begin(), manifest.end(), '\n') == static_cast<long>(files));
    }
    SECTION("davn verify says ok for every file and exits 0") {
        const auto r = verify(bag);
        INFO(r.err);
        CHECK(r.status == 0);
        for (const auto& [path, content] : tree(bag)) {
            INFO(path);
            // The tag manifest is what checks the others.
            if (path != "tagmanifest-sha256.txt") CHECK(status_of(r.out, path) == "ok");
        }
        CHECK_THAT(r.out, Catch::Contains("ok       data/datasets/d010-s3-range_m400.h5: dataset-v2"));
        CHECK_THAT(r.out, !Catch::Contains("MISMATCH"));
    }
    SECTION("the traces are stored compressed with their content hash") {
        const auto stored = bag / "data/traces/d010-s3.h5";
        const auto original = sweep() / index["datasets"][0]["trace"].get<std::string>();
        CHECK(davn::formats::h5::File::open(stored).root().attr_string("content_hash") ==
              davn::formats::h5::File::open(original).root().attr_string("content_hash"));
        CHECK(fs::file_size(stored) < fs::file_size(original));
    }
}

TEST_CASE("verify names the file of every kind of damage and exits 1", "[release]") {
    TempDir dir("davn-release-damage");
    const auto bag = copy_of_bag(dir);
    std::string file, status = "MISMATCH";
    // Each section damages the bag, then verifies it: each asserts.
    const auto expect = [&] {
        const auto r = verify(bag);
        INFO(r.out << r.err);
        CHECK(r.status == 1);
        CHECK(status_of(r.out, file) == status);
        CHECK_THAT(r.err, Catch::Contains("does not check"));
    };
    SECTION("a flipped byte in a dataset") {
        file = "data/datasets/d010-s3-range_m450.h5";
        flip_byte(bag / file, fs::file_size(bag / file) / 2);
        expect();
    }
    SECTION("a flipped byte in a trace") {
        file = "data/traces/d010-s3.h5";
        flip_byte(bag / file, 100);
        expect();
    }
    SECTION("a flipped byte in a run's file") {
        file = "data/runs/d010-s3/routes.rou.xml";
        flip_byte(bag / file, 10);
        expect();
    }
    SECTION("a flipped byte in a config") {
        file = "data/configs/d010-s3-range_m400.toml";
        flip_byte(bag / file, 3);
        expect();
    }
    SECTION("a flipped byte in a tag file") {
        file = "CITATION.cff";
        flip_byte(bag / file, 3);
        expect();
    }
    SECTION("a flipped byte in croissant.json") {
        file = "croissant.json";
        flip_byte(bag / file, fs::file_size(bag / file) / 2);
        expect();
    }
    SECTION("a missing file") {
        file = "data/runs/d010-s3/collisions.xml";
        status = "MISSING";
        fs::remove(bag / file);
        expect();
    }
    SECTION("an extra file") {
        file = "data/datasets/extra.h5";
        status = "EXTRA";
        fs::copy_file(bag / "data/datasets/d010-s3-range_m400.h5", bag / file);
        expect();
    }
    SECTION("a config edited, and the manifests made to match") {
        file = "data/datasets/d010-s3-range_m400.h5";
        const auto cfg = bag / "data/configs/d010-s3-range_m400.toml";
        auto text = read_file(cfg);
        const auto at = text.find("range_m = 400");
        REQUIRE(at != std::string::npos);
        text.replace(at, 13, "range_m = 420");
        write_file(cfg, text);
        reseal(bag);
        expect();
    }
    SECTION("a dataset swapped for another, and the manifests made to match") {
        file = "data/datasets/d010-s3-range_m400.h5";
        fs::copy_file(bag / "data/datasets/d010-s3-range_m450.h5", bag / file, fs::copy_options::overwrite_existing);
        reseal(bag);
        expect();
    }
    SECTION("a dataset and its config removed, and the manifests made to match") {
        file = "data/datasets/d010-s3-range_m450.h5";
        status = "MISSING";
        fs::remove(bag / file);
        fs::remove(bag / "data/configs/d010-s3-range_m450.toml");
        reseal(bag);
        expect();
    }
    SECTION("a file added to the payload, and the manifests made to match") {
        file = "data/datasets/evil.h5";
        status = "EXTRA";
        fs::copy_file(bag / "data/datasets/d010-s3-range_m400.h5", bag / file);
        reseal(bag);
        expect();
    }
    SECTION("a run's file replaced, and the manifests made to match") {
        file = "data/runs/d010-s3/sumo.log";
        write_file(bag / file, "nothing happened\n");
        reseal(bag);
        expect();
    }
    SECTION("a run's manifest edited, and the bag's manifests made to match") {
        file = "data/traces/d010-s3.h5";  // it records its run's manifest's sha256
        const auto m = bag / "data/runs/d010-s3/manifest.json";
        auto j = json::parse(read_file(m));
        j["parameters"]["seed"] = 4;
        write_file(m, j.dump(2) + "\n");
        reseal(bag);
        expect();
    }
    SECTION("the record's parameters of two datasets swapped, and the manifests made to match") {
        file = "data/datasets/d010-s3-range_m400.h5";
        auto rec = json::parse(read_file(bag / "data/release.json"));
        std::swap(rec["datasets"][0]["parameters"], rec["datasets"][1]["parameters"]);
        write_file(bag / "data/release.json", rec.dump(2) + "\n");
        reseal(bag);
        expect();
    }
    SECTION("a tag file edited, and the tag manifest made to match") {
        file = "CITATION.cff";
        auto text = read_file(bag / file);
        text.replace(text.find("CC-BY-4.0"), 9, "CC0-1.0");
        write_file(bag / file, text);
        reseal(bag);
        expect();
    }
    SECTION("a sha256 in croissant.json edited, and the tag manifest made to match") {
        file = "croissant.json";
        auto j = json::parse(read_file(bag / file));
        j["distribution"][0]["sha256"] = std::string(64, '0');
        write_file(bag / file, j.dump(2) + "\n");
        reseal(bag);
        expect();
    }
    SECTION("a symbolic link in the bag") {
        file = "data/runs/d010-s3/link";
        status = "EXTRA";
        fs::create_symlink("/etc/hostname", bag / file);
        expect();
    }
}

TEST_CASE("verify refuses a release record whose names leave the bag", "[release]") {
    TempDir dir("davn-release-names");
    const auto bag = copy_of_bag(dir);
    auto rec = json::parse(read_file(bag / "data/release.json"));
    rec["datasets"][0]["name"] = "../../outside";
    write_file(bag / "data/release.json", rec.dump(2) + "\n");
    reseal(bag);
    const auto r = verify(bag, {"--regenerate"});
    INFO(r.out << r.err);
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains((bag / "data/release.json").string()) &&
                          Catch::Contains("'../../outside' is not a plain name"));
    CHECK_FALSE(fs::exists(dir.path().parent_path() / "outside.h5"));
}

TEST_CASE("verify names a release record it cannot read", "[release]") {
    TempDir dir("davn-release-record");
    const auto bag = copy_of_bag(dir);
    auto rec = json::parse(read_file(bag / "data/release.json"));
    rec["datasets"][0]["steps"] = "many";
    write_file(bag / "data/release.json", rec.dump(2) + "\n");
    reseal(bag);
    const auto r = verify(bag);
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("davn: error: cannot read " + (bag / "data/release.json").string() + ": "));
}

TEST_CASE("verify --regenerate replays every dataset to the same bytes", "[release]") {
    const auto r = verify(pristine(), {"--regenerate", "-q"});
    INFO(r.out << r.err);
    CHECK(r.status == 0);
    for (const char* d : {"data/datasets/d010-s3-range_m400.h5", "data/datasets/d010-s3-range_m450.h5"}) {
        CHECK_THAT(r.out, Catch::Contains(fmt::format("ok       {}: regenerated from its trace and config: the same "
                                                      "bytes (same davn build)",
                                                      d)));
    }
}

TEST_CASE("verify --regenerate=scratch reruns SUMO and finds the same content hashes", "[release][sumo]") {
    const auto r = verify(pristine(), {"--regenerate=scratch", "-j", "2", "-q"});
    INFO(r.out << r.err);
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("ok       data/traces/d010-s3.h5: regenerated from scratch (SUMO, ingest): the "
                                      "same content hash"));
    CHECK_THAT(r.out, Catch::Contains("ok       data/datasets/d010-s3-range_m450.h5: regenerated from scratch: the "
                                      "same content hash"));
    // Under the frozen clock the run is the same bytes, too.
    CHECK_THAT(r.out, Catch::Contains("ok       data/runs/d010-s3: regenerated from scratch: its 12 files the same "
                                      "bytes, the manifest aside"));

    SECTION("a SUMO that simulates other traffic is named, file by file") {
        // The real SUMO with another seed on its command line (it overrides the config's).
        TempDir dir("davn-release-sumo");
        write_file(dir / "sumo", "#!/bin/sh\nif [ \"$1\" = --version ]; then exec sumo --version; fi\n"
                                 "exec sumo \"$@\" --seed 4\n");
        fs::permissions(dir / "sumo", fs::perms::owner_all);
        const auto v = run_davn({"verify", pristine().string(), "--regenerate=scratch", "-q"},
                                {"DAVN_SUMO=" + (dir / "sumo").string()});
        INFO(v.out << v.err);
        CHECK(v.status == 1);
        CHECK_THAT(v.out, Catch::Contains("MISMATCH data/runs/d010-s3: regenerated from scratch: collisions.xml, "
                                          "fcd.xml.gz differ"));
    }

    SECTION("another SUMO version is named and refused unless allowed") {
        // The real SUMO, behind a wrapper that gives another version.
        TempDir dir("davn-release-sumo");
        write_file(dir / "sumo", "#!/bin/sh\nif [ \"$1\" = --version ]; then echo 'Eclipse SUMO sumo Version 0.9.0'; "
                                 "exit 0; fi\nexec sumo \"$@\"\n");
        fs::permissions(dir / "sumo", fs::perms::owner_all);
        const std::vector<std::string> env{"DAVN_SUMO=" + (dir / "sumo").string()};
        auto v = run_davn({"verify", pristine().string(), "--regenerate=scratch", "-q"}, env);
        INFO(v.out << v.err);
        CHECK(v.status == 1);
        CHECK_THAT(v.out, Catch::Contains("MISMATCH sumo: data/runs/d010-s3 was made with 'Eclipse SUMO sumo Version "
                                          "1.15.0', this machine has 'Eclipse SUMO sumo Version 0.9.0'"));
        CHECK_THAT(v.out, !Catch::Contains("regenerated"));
        // Allowed, it regenerates, and names the hashes that differ: the
        // trace records the SUMO version.
        v = run_davn({"verify", pristine().string(), "--regenerate=scratch", "--allow-other-sumo", "-q"}, env);
        CHECK(v.status == 1);
        CHECK_THAT(v.out, Catch::Contains("--allow-other-sumo: regenerating anyway"));
        CHECK_THAT(v.out, Catch::Contains("MISMATCH data/traces/d010-s3.h5: regenerated from scratch with content hash"));
    }
}

TEST_CASE("two releases of the same inputs are the same bytes, archives too", "[release]") {
    TempDir dir("davn-release-twice");
    // The archive sits beside the bag, named NAME-VERSION.tar.gz.
    const auto archive = dir / "davn-test-1.0.0.tar.gz";
    std::string archives[2];
    for (int n = 0; n < 2; ++n) {
        const auto r = release(dir / (n == 0 ? "a" : "b"), {"--archive"});
        INFO(r.err);
        REQUIRE(r.status == 0);
        REQUIRE(fs::exists(archive));
        archives[n] = read_file(archive);
        fs::remove(archive);
    }
    CHECK(tree(dir / "a") == tree(dir / "b"));
    CHECK(archives[0] == archives[1]);
    // gzip without a timestamp: MTIME (bytes 4-7) is zero.
    REQUIRE(archives[0].size() > 10);
    CHECK(archives[0].substr(4, 4) == std::string(4, '\0'));
    write_file(archive, archives[0]);
    const auto list = run("/bin/tar", {"-tvzf", archive.string()});
    REQUIRE(list.status == 0);
    CHECK_THAT(list.out, Catch::Contains(" 0/0 ") && Catch::Contains("davn-test-1.0.0/bagit.txt"));
    // Unpacked, it is the bag.
    fs::create_directory(dir / "x");
    REQUIRE(run("/bin/tar", {"-xzf", archive.string(), "-C", (dir / "x").string()}).status == 0);
    CHECK(tree(dir / "x/davn-test-1.0.0") == tree(dir / "a"));

    SECTION("the modes of the source files do not reach the archive, nor does a trailing '/'") {
        fs::copy(sweep(), dir / "sw", fs::copy_options::recursive);
        const auto index = json::parse(read_file(dir / "sw/index.json"));
        fs::permissions(dir / "sw" / index["datasets"][0]["dataset"].get<std::string>(), fs::perms::owner_exec,
                        fs::perm_options::add);
        fs::create_directory(dir / "other");
        // "other/" does not exist yet: release makes it.
        const auto o = run_davn({"release", (dir / "sw/index.json").string(), "-o", (dir / "other/bag/").string(),
                                 "--name", "davn-test", "--version", "1.0.0", "--date", "2026-12-01", "--archive"});
        INFO(o.err);
        REQUIRE(o.status == 0);
        CHECK(read_file(dir / "other/davn-test-1.0.0.tar.gz") == archives[0]);
        CHECK_FALSE(fs::exists(dir / "other/bag/davn-test-1.0.0.tar.gz"));
    }
    SECTION("another date changes the bag's date, not the files it carries") {
        const auto o = run_davn({"release", (sweep() / "index.json").string(), "-o", (dir / "d").string(), "--name",
                                 "davn-test", "--version", "1.0.0"},
                                {"SOURCE_DATE_EPOCH=1767225600"});  // 2026-01-01
        REQUIRE(o.status == 0);
        CHECK_THAT(read_file(dir / "d/bag-info.txt"), Catch::Contains("Bagging-Date: 2026-01-01\n"));
        // The release record holds the date; the files it describes are the same.
        for (const auto& [path, bytes] : tree(dir / "a/data")) {
            INFO(path);
            if (path != "release.json") CHECK(read_file(dir / "d/data" / path) == bytes);
        }
    }
}

TEST_CASE("release refuses what it cannot vouch for, naming it, and leaves no output", "[release]") {
    TempDir dir("davn-release-refuse");
    SECTION("an output that exists") {
        fs::create_directory(dir / "bag");
        const auto r = release(dir / "bag");
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains((dir / "bag").string()) && Catch::Contains("--force"));
        CHECK(fs::is_empty(dir / "bag"));
    }
    SECTION("a dataset that does not validate") {
        fs::copy(sweep(), dir / "sw", fs::copy_options::recursive);
        const auto index = json::parse(read_file(dir / "sw/index.json"));
        const auto ds = dir / "sw" / index["datasets"][1]["dataset"].get<std::string>();
        flip_byte(ds, fs::file_size(ds) / 2);
        const auto r = run_davn({"release", (dir / "sw/index.json").string(), "-o", (dir / "bag").string(), "--name",
                                 "x", "--version", "1.0.0", "--date", "2026-12-01"});
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains(index["datasets"][1]["dataset"].get<std::string>()));
        CHECK_FALSE(fs::exists(dir / "bag"));
    }
    SECTION("a missing trace or run") {
        fs::copy(sweep(), dir / "sw", fs::copy_options::recursive);
        const auto index = json::parse(read_file(dir / "sw/index.json"));
        // Each section removes one, then releases: each asserts.
        const auto refused_without = [&](const std::string& gone) {
            fs::remove_all(dir / "sw" / gone);
            const auto r = run_davn({"release", (dir / "sw/index.json").string(), "-o", (dir / "bag").string(),
                                     "--name", "x", "--version", "1.0.0", "--date", "2026-12-01"});
            CHECK(r.status == 1);
            CHECK_THAT(r.err, Catch::Contains(gone));
            CHECK_FALSE(fs::exists(dir / "bag"));
            for (const auto& e : fs::directory_iterator(dir.path())) {
                CHECK_THAT(e.path().filename().string(), !Catch::Contains(".tmp"));
            }
        };
        SECTION("trace") { refused_without(index["datasets"][0]["trace"].get<std::string>()); }
        SECTION("run") { refused_without(index["datasets"][0]["run"].get<std::string>()); }
    }
    SECTION("an index that is not one") {
        write_file(dir / "index.json", R"({"sweep": "s", "datasets": [{"dataset": 3}]})");
        const auto r = run_davn({"release", (dir / "index.json").string(), "-o", (dir / "bag").string(), "--name",
                                 "x", "--version", "1.0.0", "--date", "2026-12-01"});
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains("cannot read " + (dir / "index.json").string()));
        CHECK_FALSE(fs::exists(dir / "bag"));
    }
    SECTION("a version or date that is not one") {
        auto r = run_davn({"release", (sweep() / "index.json").string(), "-o", (dir / "bag").string(), "--name", "x",
                           "--version", "1.0", "--date", "2026-12-01"});
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("--version"));
        r = run_davn({"release", (sweep() / "index.json").string(), "-o", (dir / "bag").string(), "--name", "x",
                      "--version", "1.0.0", "--date", "2026-02-30"});
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("--date"));
    }
}

TEST_CASE("the tag files describe the release: datasheet, CITATION.cff, DataCite, PROV", "[release]") {
    const auto& bag = pristine();
    const auto rec = json::parse(read_file(bag / "data/release.json"));

    SECTION("the datasheet lists every feature with its unit, and every dataset with its hash") {
        const auto readme = read_file(bag / "README.md");
        for (const char* f : {"mean_delay", "mean_energy", "mean_risky_time", "mean_blocking_time", "heading"}) {
            CHECK_THAT(readme, Catch::Contains(fmt::format("`{}`", f)));
        }
        for (const auto& d : rec["datasets"]) {
            CHECK_THAT(readme, Catch::Contains(d["content_hash"].get<std::string>()));
        }
        CHECK_THAT(readme, Catch::Contains("h5py") && Catch::Contains("xarray") &&
                               Catch::Contains("davn verify") && Catch::Contains("--regenerate=scratch"));
        CHECK_THAT(readme, Catch::Contains("deadline"));
    }
    SECTION("CITATION.cff has the keys CFF 1.2 requires") {
        const auto cff = read_file(bag / "CITATION.cff");
        CHECK_THAT(cff, Catch::StartsWith("cff-version: 1.2.0\n"));
        for (const char* k : {"\nmessage: ", "\ntitle: ", "\nauthors:\n  - name: ", "\nversion: \"1.0.0\"\n",
                              "\ndate-released: \"2026-12-01\"\n", "\ntype: dataset\n",
                              "\nlicense: \"CC-BY-4.0\"\n"}) {
            CHECK_THAT(cff, Catch::Contains(k));
        }
    }
    SECTION("datacite.json has DataCite 4's mandatory properties") {
        const auto d = json::parse(read_file(bag / "datacite.json"));
        const auto& a = d["data"]["attributes"];
        CHECK(a["creators"].size() >= 1);
        CHECK(a["titles"][0]["title"].is_string());
        CHECK((a["publisher"].is_string() || a["publisher"].is_object()));
        CHECK(a["publicationYear"] == "2026");
        CHECK(a["types"]["resourceTypeGeneral"] == "Dataset");
        CHECK(a["version"] == "1.0.0");
        CHECK(a["rightsList"][0]["rightsIdentifier"] == "CC-BY-4.0");  // SPDX
        CHECK(a["rightsList"][0]["rightsIdentifierScheme"] == "SPDX");
        CHECK(a["descriptions"].size() >= 1);
        CHECK(a["relatedIdentifiers"].size() >= 1);
        // The DOI is assigned on deposit; until then DataCite's placeholder.
        CHECK(a["identifiers"][0]["identifierType"] == "DOI");
        CHECK(a["identifiers"][0]["identifier"] == "(:tba)");
        // The report has no DOI: a related item, SUMO's paper an identifier.
        CHECK(a["relatedItems"][0]["relatedItemType"] == "Report");
        CHECK(a["relatedIdentifiers"][0]["relatedIdentifier"] == "10.1109/ITSC.2018.8569938");
    }
    SECTION("provenance.json is PROV-JSON whose entities carry the files' sha256") {
        const auto p = json::parse(read_file(bag / "provenance.json"));
        for (const char* k : {"prefix", "entity", "activity", "agent", "wasGeneratedBy", "used",
                              "wasAssociatedWith"}) {
            CHECK(p.contains(k));
        }
        std::size_t datasets = 0;
        for (const auto& [id, e] : p["entity"].items()) {
            if (!e.contains("davn:sha256")) continue;
            const auto rel = id.substr(id.find(':') + 1);
            INFO(id);
            REQUIRE(fs::exists(bag / rel));
            CHECK(e["davn:sha256"] == davn::sha256_file(bag / rel));
            datasets += e["prov:type"] == "davn:Dataset";
        }
        CHECK(datasets == 2);
        std::set<std::string> kinds;
        for (const auto& [id, a] : p["activity"].items()) kinds.insert(a["prov:type"].get<std::string>());
        CHECK(kinds == std::set<std::string>{"davn:traffic", "davn:ingest", "davn:replay"});
    }
}

TEST_CASE("croissant.json lists every payload file with the manifest's sha256, and the scores and features",
          "[release][croissant]") {
    const auto& bag = pristine();
    const auto c = json::parse(read_file(bag / "croissant.json"));
    const auto rec = json::parse(read_file(bag / "data/release.json"));
    CHECK(c["@context"].is_object());  // inline: a JSON-LD reader fetches nothing
    CHECK(c["conformsTo"] == "http://mlcommons.org/croissant/1.0");
    CHECK(c["rai:hasSyntheticData"] == true);
    CHECK(c["datePublished"] == "2026-12-01");

    SECTION("one FileObject per line of manifest-sha256.txt, with its sha256 and size") {
        std::map<std::string, std::string> manifest, listed;
        std::istringstream in(read_file(bag / "manifest-sha256.txt"));
        for (std::string line; std::getline(in, line);) manifest[line.substr(66)] = line.substr(0, 64);
        for (const auto& f : c["distribution"]) {
            REQUIRE(f["@type"] == "cr:FileObject");
            const auto path = f["contentUrl"].get<std::string>();
            INFO(path);
            CHECK(listed.emplace(path, f["sha256"].get<std::string>()).second);
            CHECK(f["@id"] == path);
            CHECK(f["contentSize"] == fmt::format("{} B", fs::file_size(bag / path)));
            CHECK(f["encodingFormat"].is_string());
        }
        CHECK(listed == manifest);
        CHECK(manifest.size() == tree(bag / "data").size());
        const auto format_of = [&](const std::string& path) {
            for (const auto& f : c["distribution"]) {
                if (f["contentUrl"] == path) return f["encodingFormat"].get<std::string>();
            }
            return std::string();
        };
        CHECK(format_of("data/datasets/d010-s3-range_m400.h5") == "application/x-hdf5");
        CHECK(format_of("data/release.json") == "application/json");
        CHECK(format_of("data/configs/d010-s3-range_m400.toml") == "application/toml");
        CHECK(format_of("data/runs/d010-s3/fcd.xml.gz") == "application/gzip");
        CHECK(format_of("data/runs/d010-s3/routes.rou.xml") == "application/xml");
        CHECK(format_of("data/runs/d010-s3/sumo.log") == "text/plain");
    }
    SECTION("the scores are a record set of a field per score key, read from data/release.json") {
        std::map<std::string, json> sets;
        for (const auto& s : c["recordSet"]) sets[s["@id"].get<std::string>()] = s;
        REQUIRE(sets.contains("scores"));
        CHECK(sets.contains("index"));
        std::set<std::string> fields, keys;
        for (const auto& f : sets["scores"]["field"]) {
            fields.insert(f["name"].get<std::string>());
            CHECK(f["description"].is_string());
            if (f.contains("source")) {
                CHECK(f["source"]["fileObject"]["@id"] == "data/release.json");
                CHECK(f["source"]["extract"]["jsonPath"] == "$.datasets[*].score." + f["name"].get<std::string>());
            }
        }
        for (const auto& [k, v] : rec["datasets"][0]["score"].items()) keys.insert(k);
        CHECK(fields == keys);
    }
    SECTION("the features are the layout's, each with its unit and meaning") {
        json features;
        for (const auto& s : c["recordSet"]) {
            if (s["@id"] == "features") features = s["data"];
        }
        const auto names = davn::formats::feature_names();
        REQUIRE(features.size() == names.size());
        for (std::size_t f = 0; f < names.size(); ++f) {
            INFO(names[f]);
            CHECK(features[f]["features/name"] == names[f]);
            CHECK(features[f]["features/index"] == f);
            CHECK_FALSE(features[f]["features/unit"].get<std::string>().empty());
            CHECK_FALSE(features[f]["features/description"].get<std::string>().empty());
        }
    }
    SECTION("the limits are the datasheet's") {
        const auto readme = read_file(bag / "README.md");
        REQUIRE(c["rai:dataLimitations"].size() >= 4);
        for (const auto& l : c["rai:dataLimitations"]) CHECK_THAT(readme, Catch::Contains("- " + l.get<std::string>()));
        CHECK_THAT(readme, Catch::Contains("| `croissant.json` |"));
    }
}

TEST_CASE("a release may name datasets directly, with their traces and runs, and leave the FCD out",
          "[release][sumo]") {
    TempDir dir("davn-release-direct");
    const auto index = json::parse(read_file(sweep() / "index.json"));
    const auto& d = index["datasets"][0];
    const auto bag = dir / "bag";
    auto r = run_davn({"release", (sweep() / d["dataset"].get<std::string>()).string(), "--trace",
                       (sweep() / d["trace"].get<std::string>()).string(), "--run",
                       (sweep() / d["run"].get<std::string>()).string(), "-o", bag.string(), "--name", "one",
                       "--version", "0.1.0", "--date", "2026-12-01", "--no-fcd"});
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(fs::exists(bag / "data/datasets/d010-s3-report.h5"));
    CHECK(fs::exists(bag / "data/runs/d010-s3/manifest.json"));
    CHECK_FALSE(fs::exists(bag / "data/runs/d010-s3/fcd.xml.gz"));
    // Without the FCD the run is still enough to regenerate from scratch.
    r = verify(bag, {"--regenerate=scratch", "-q"});
    INFO(r.out);
    CHECK(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("ok       data/datasets/d010-s3-report.h5: regenerated from scratch"));

    SECTION("a dataset named by the index and directly is released once") {
        r = run_davn({"release", (sweep() / "index.json").string(), (sweep() / d["dataset"].get<std::string>()).string(),
                      "-o", (dir / "b3").string(), "--name", "one", "--version", "0.1.0", "--date", "2026-12-01"});
        INFO(r.err);
        REQUIRE(r.status == 0);
        CHECK(json::parse(read_file(dir / "b3/data/release.json"))["datasets"].size() == 2);
        r = run_davn({"release", (sweep() / "index.json").string(), (sweep() / "index.json").string(), "-o",
                      (dir / "b4").string(), "--name", "one", "--version", "0.1.0", "--date", "2026-12-01"});
        CHECK(r.status == 2);
        CHECK_THAT(r.err, Catch::Contains("one sweep's index.json"));
    }
    SECTION("a dataset whose trace is not given is refused") {
        r = run_davn({"release", (sweep() / d["dataset"].get<std::string>()).string(), "-o", (dir / "b2").string(),
                      "--name", "one", "--version", "0.1.0", "--date", "2026-12-01"});
        CHECK(r.status == 1);
        CHECK_THAT(r.err, Catch::Contains(d["dataset"].get<std::string>()) && Catch::Contains("--trace"));
    }
}
