// SPDX-License-Identifier: MIT
#pragma once

// SUMO's FCD on its way into a run folder. SUMO writes plain XML into a
// FIFO; davn reads it and, in one pass over the same bytes, compresses it
// into the stored file (off SUMO's thread), scans it for the run check and,
// when asked, hands it to a trace's parser.

#include "ingest/fcd_check.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace davn::ingest {

class ByteQueue;

class FcdStream {
public:
    // Makes `fifo` a FIFO and starts reading it into `file` (gzip, named by
    // its file name in messages); `parser`, when given, receives every byte
    // too. davn::Error when the FIFO or the file cannot be made.
    FcdStream(const std::filesystem::path& fifo, const std::filesystem::path& file,
              std::shared_ptr<ByteQueue> parser);
    ~FcdStream();
    FcdStream(const FcdStream&) = delete;
    FcdStream& operator=(const FcdStream&) = delete;

    struct Result {
        FcdScan scan;                       // of every byte SUMO wrote
        std::optional<std::string> failure; // the bytes could not be read, scanned or stored
        std::uint64_t xml_bytes = 0;
        std::string sha256;                 // of the stored file, once written
    };
    // Once SUMO has ended: reads what is left, finishes the file, closes
    // the parser's queue with the file's facts and removes the FIFO.
    Result finish();

    struct Impl;

private:
    std::unique_ptr<Impl> m_impl;
};

} // namespace davn::ingest
