// SPDX-License-Identifier: MIT
#include "common/sha256.hpp"

#include "common/error.hpp"

#include <fmt/format.h>
#include <openssl/evp.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace davn {

// Owns the EVP context, so a moved-over Sha256 frees the one it replaces.
struct Sha256::Impl {
    EVP_MD_CTX* ctx = nullptr;
    bool done = false;

    Impl() = default;
    ~Impl() {
        if (ctx != nullptr) {
            EVP_MD_CTX_free(ctx);
        }
    }
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;
};

Sha256::Sha256() : m_impl(std::make_unique<Impl>()) {
    m_impl->ctx = EVP_MD_CTX_new();
    if (m_impl->ctx == nullptr || EVP_DigestInit_ex(m_impl->ctx, EVP_sha256(), nullptr) != 1) {
        throw Error("cannot initialise SHA-256 (OpenSSL)");
    }
}

Sha256::~Sha256() = default;

Sha256::Sha256(Sha256&&) noexcept = default;
Sha256& Sha256::operator=(Sha256&&) noexcept = default;

void Sha256::update(std::span<const std::byte> bytes) {
    if (m_impl->done) {
        throw std::logic_error("Sha256::update after hex_digest");
    }
    if (EVP_DigestUpdate(m_impl->ctx, bytes.data(), bytes.size()) != 1) {
        throw Error("cannot update SHA-256 (OpenSSL)");
    }
}

void Sha256::update(std::string_view text) {
    update(std::as_bytes(std::span(text.data(), text.size())));
}

std::string Sha256::hex_digest() {
    std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
    unsigned int len = 0;
    if (m_impl->done || EVP_DigestFinal_ex(m_impl->ctx, md.data(), &len) != 1) {
        throw Error("cannot finish SHA-256 (OpenSSL)");
    }
    m_impl->done = true;
    std::string hex;
    hex.reserve(2 * len);
    for (unsigned int i = 0; i < len; ++i) {
        hex += fmt::format("{:02x}", md[i]);
    }
    return hex;
}

std::string sha256_hex(std::string_view text) {
    Sha256 h;
    h.update(text);
    return h.hex_digest();
}

std::string sha256_file(const std::filesystem::path& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) {
        throw Error(fmt::format("cannot open '{}' to hash it: {}", path.string(), std::strerror(errno)));
    }
    Sha256 h;
    std::vector<std::byte> buf(1 << 20);
    std::size_t n = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) {
        h.update(std::span(buf.data(), n));
    }
    const bool failed = std::ferror(f) != 0;
    std::fclose(f);
    if (failed) {
        throw Error(fmt::format("cannot read '{}' to hash it", path.string()));
    }
    return h.hex_digest();
}

} // namespace davn
