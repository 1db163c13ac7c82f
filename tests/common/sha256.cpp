// SPDX-License-Identifier: MIT
#include "common/sha256.hpp"
#include "tests/support/run.hpp"

#include <catch2/catch.hpp>

using davn::sha256_hex;

TEST_CASE("sha256 of known strings", "[common][sha256]") {
    // FIPS 180-2 test vectors.
    CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST_CASE("sha256 of a file equals sha256 of its bytes fed in pieces", "[common][sha256]") {
    davn::test::TempDir dir;
    std::string text(3'000'000, 'x');
    for (std::size_t i = 0; i < text.size(); i += 7) {
        text[i] = static_cast<char>('a' + i % 26);
    }
    davn::test::write_file(dir / "f", text);
    davn::Sha256 h;
    h.update(std::string_view(text).substr(0, 1'000'001));
    h.update(std::string_view(text).substr(1'000'001));
    CHECK(davn::sha256_file(dir / "f") == h.hex_digest());
}

TEST_CASE("sha256 of a missing file names it", "[common][sha256]") {
    CHECK_THROWS_WITH(davn::sha256_file("/nonexistent/x"),
                      Catch::StartsWith("cannot open '/nonexistent/x' to hash it"));
}

TEST_CASE("a moved-into sha256 continues the moved-from computation", "[common][sha256]") {
    davn::Sha256 a;
    a.update("ab");
    davn::Sha256 b;
    b.update("unrelated");
    b = std::move(a);  // b's old context is released (LeakSanitizer checks it in the sanitize build)
    b.update("c");
    CHECK(b.hex_digest() == sha256_hex("abc"));
}
