// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>

namespace davn {

// Incremental SHA-256 (OpenSSL EVP). Digests are lower-case hex.
class Sha256 {
public:
    Sha256();
    ~Sha256();
    Sha256(Sha256&&) noexcept;
    Sha256& operator=(Sha256&&) noexcept;
    Sha256(const Sha256&) = delete;
    Sha256& operator=(const Sha256&) = delete;

    void update(std::span<const std::byte> bytes);
    void update(std::string_view text);
    // Ends the computation; the object cannot be updated afterwards.
    std::string hex_digest();

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

std::string sha256_hex(std::string_view text);
std::string sha256_file(const std::filesystem::path& path);

// A digest as messages and sweep file names show it: its first 16 hex digits.
inline std::string short_digest(const std::string& hex) { return hex.substr(0, 16); }

} // namespace davn
