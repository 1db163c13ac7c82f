// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace davn::ingest {

// Where a byte of the uncompressed XML sits in the original file.
struct Place {
    std::uint64_t line = 1;
    std::uint64_t column = 1;
};

// Moves `p` over `bytes`: a new line at each '\n'; columns count
// characters, not UTF-8 continuation bytes. The one line:column counter.
void advance(Place& p, std::string_view bytes) noexcept;

// "name:line:column" of byte `offset` of `text` (clamped to its end).
std::string place_in_text(std::string_view name, std::string_view text, std::uint64_t offset);

// "fcd.xml:1043:17": file name (not the full path) and 1-based line:column
// of byte `offset` of the uncompressed XML. Re-reads the file up to the
// offset, so it costs nothing until an error needs it.
std::string where(const std::filesystem::path& path, std::uint64_t offset);
Place place_of(const std::filesystem::path& path, std::uint64_t offset);

// The name used in messages: the file name without its folder.
std::string display_name(const std::filesystem::path& path);

// True when the file starts with the gzip magic bytes (1f 8b).
bool is_gzip(const std::filesystem::path& path);

// Where the uncompressed bytes of an FCD come from, and what is known of
// the file that holds them.
class ByteSource {
public:
    virtual ~ByteSource() = default;

    // Copies up to n bytes into dst; 0 means the end of the data. Throws
    // davn::Error on a read error or corrupt data.
    virtual std::size_t read(char* dst, std::size_t n) = 0;

    virtual bool gzip() const = 0;
    // A gzip stream that ended before its end-of-stream marker (the file was
    // cut short). Valid once read() returned 0.
    virtual bool gzip_truncated() const = 0;
    // sha256 of the file's bytes (compressed bytes for .gz) and its size;
    // valid once read() returned 0.
    virtual std::string sha256() const = 0;
    virtual std::uint64_t file_bytes() const = 0;
};

// The bytes of a .xml or .xml.gz file (detected by its magic bytes), with
// the sha256 of the file's own bytes computed on the way. With `prefetch`,
// reading, decompressing and hashing run on a second thread, a few blocks
// ahead of the consumer.
class ByteStream final : public ByteSource {
public:
    ByteStream(const std::filesystem::path& path, bool prefetch = true);
    ~ByteStream() override;
    ByteStream(const ByteStream&) = delete;
    ByteStream& operator=(const ByteStream&) = delete;

    std::size_t read(char* dst, std::size_t n) override;
    bool gzip() const override;
    bool gzip_truncated() const override;
    std::string sha256() const override;
    std::uint64_t file_bytes() const override;

    struct Impl;

private:
    std::unique_ptr<Impl> m_impl;
};

// Bytes handed over by another thread as they arrive (davn traffic's FCD on
// its way into fcd.xml.gz); the facts of the file that stores them come at
// the end. The queue holds at most `capacity` bytes: push() waits for room,
// so memory stays bounded whichever side is faster.
class ByteQueue final : public ByteSource {
public:
    explicit ByteQueue(std::size_t capacity = std::size_t{4} << 20);
    ~ByteQueue() override;
    ByteQueue(const ByteQueue&) = delete;
    ByteQueue& operator=(const ByteQueue&) = delete;

    // Producer side.
    void push(std::string_view bytes);  // dropped once the reader gave up
    struct FileFacts {
        bool gzip = false;
        std::string sha256;
        std::uint64_t bytes = 0;
    };
    void close(FileFacts facts);         // the end of the bytes
    void abort(std::string why);         // read() throws davn::Error(why); nothing once closed

    // Consumer side.
    std::size_t read(char* dst, std::size_t n) override;
    void give_up();                      // the reader stops: push() no longer waits
    bool gzip() const override;
    bool gzip_truncated() const override;
    std::string sha256() const override;
    std::uint64_t file_bytes() const override;

    struct Impl;

private:
    std::unique_ptr<Impl> m_impl;
};

} // namespace davn::ingest
