// SPDX-License-Identifier: MIT
#pragma once

// `davn traffic`: a SUMO run (traffic/) whose files ingest/ reads as SUMO
// writes them, and, when asked, the run's trace made from its FCD as it
// passes (the trace `davn ingest RUN_DIR` makes, ready when SUMO ends).

#include "formats/run_record.hpp"
#include "pipeline/ingest.hpp"
#include "traffic/run.hpp"

#include <chrono>
#include <filesystem>
#include <optional>

namespace davn::pipeline {

struct TrafficOptions {
    traffic::RunOptions run;
    // Also make the run's trace here, as SUMO writes its FCD (with
    // run.force, an existing one is replaced). Empty: no trace.
    std::filesystem::path trace;
};

struct TrafficResult {
    traffic::RunResult run;
    std::optional<IngestResult> trace;  // when a trace was asked for and the run was ok
    bool trace_read_again = false;      // the trace was made from the stored FCD, not the stream
    double trace_latency_s = 0.0;       // from SUMO's end until the trace was complete
};

// Runs SUMO as traffic::run_traffic does. A trace inside RUN_DIR is
// refused (UsageError): the run's commit would delete it. The trace is
// made only for a run that is ok; errors of the trace are thrown once the
// run is recorded.
TrafficResult run_traffic(const TrafficOptions& options);

// A run's inputs as the traffic_* attributes of the traces and datasets made
// from it (traffic::for_each_run_attribute), and back: nothing for a file
// without them; davn::Error naming `file` for one with some missing or of
// another type.
formats::RunRecord run_record(const traffic::RunInputs& inputs);
std::optional<traffic::RunInputs> run_inputs(const formats::RunRecord& record, const std::filesystem::path& file);

} // namespace davn::pipeline
