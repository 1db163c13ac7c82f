// SPDX-License-Identifier: MIT
#pragma once

// Writing gzip files: the FCD davn traffic stores (fcd.xml.gz). Reading
// them is ingest/source's ByteStream.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace davn::ingest {

// How davn compresses an FCD (docs/TRAFFIC.md, "Compression"): libdeflate
// at level 3 makes files 6 % larger than SUMO's own zlib at level 6 for a
// sixth of its CPU time (`bench_ingest compress` measures the choices); the
// input is cut into members of 4 MiB, compressed one at a time.
struct GzipSettings {
    int level = 3;
    std::size_t member_bytes = std::size_t{4} << 20;
};
inline constexpr GzipSettings fcd_gzip{};

// "libdeflate 1.14": the library that compressed, as the manifest records it.
std::string gzip_library();

// Writes one gzip file as its bytes arrive: the input is cut into members
// of settings.member_bytes, each compressed whole by libdeflate on a thread
// of the writer's own, so write() only copies. The result is a standard
// multi-member gzip file (RFC 1952, 2.2): gzip -t, zcat and Python's gzip
// read it as one stream. The same bytes give the same file.
class GzipWriter {
public:
    // `name` is the file's name in messages (default: the path).
    GzipWriter(std::filesystem::path path, GzipSettings settings = fcd_gzip, std::string name = {});
    ~GzipWriter();  // an unfinished file is left as far as it got
    GzipWriter(const GzipWriter&) = delete;
    GzipWriter& operator=(const GzipWriter&) = delete;

    // Never throws: after a failed write (a full disk) the bytes are
    // dropped and finish() reports it, so a reader of a pipe can go on
    // draining it.
    void write(std::string_view bytes);
    // Compresses and writes the rest and closes the file; davn::Error
    // "cannot write 'PATH': No space left on device" when anything failed.
    void finish();

    // Once finished: sha256 and size of the file, and of what it holds.
    std::string sha256() const;
    std::uint64_t file_bytes() const noexcept;
    std::uint64_t input_bytes() const noexcept;

    struct Impl;

private:
    std::unique_ptr<Impl> m_impl;
};

} // namespace davn::ingest
