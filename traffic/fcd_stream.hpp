// SPDX-License-Identifier: MIT
#pragma once

// SUMO's FCD on its way into the run folder. SUMO writes plain XML into a
// FIFO; davn reads it and, in one pass over the same bytes, compresses it
// into fcd.xml.gz (off SUMO's thread), scans it for the run check and, when
// asked, hands it to a trace's parser.

#include "ingest/fcd_check.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace davn::ingest {
class ByteQueue;
}

namespace davn::traffic {

// The FIFO's name in the run folder: the FCD file SUMO is configured with.
inline constexpr const char* fcd_fifo_name = "fcd.xml";
inline constexpr const char* fcd_file_name = "fcd.xml.gz";

class FcdStream {
public:
    // Makes DIR/fcd.xml a FIFO and starts reading it into DIR/fcd.xml.gz;
    // `parser`, when given, receives every byte too. davn::Error when the
    // FIFO or the file cannot be made.
    FcdStream(const std::filesystem::path& dir, std::shared_ptr<ingest::ByteQueue> parser);
    ~FcdStream();
    FcdStream(const FcdStream&) = delete;
    FcdStream& operator=(const FcdStream&) = delete;

    struct Result {
        ingest::FcdScan scan;               // of every byte SUMO wrote
        std::optional<std::string> failure; // the bytes could not be read, scanned or stored
        std::uint64_t xml_bytes = 0;
        std::string sha256;                 // of fcd.xml.gz, once written
    };
    // Once SUMO has ended: reads what is left, finishes fcd.xml.gz, closes
    // the parser's queue with the file's facts and removes the FIFO.
    Result finish();

    struct Impl;

private:
    std::unique_ptr<Impl> m_impl;
};

} // namespace davn::traffic
