// SPDX-License-Identifier: MIT
#include "pipeline/traffic.hpp"

#include "common/error.hpp"
#include "ingest/collisions.hpp"
#include "ingest/fcd_reader.hpp"
#include "ingest/fcd_stream.hpp"
#include "ingest/gzip.hpp"
#include "ingest/net.hpp"
#include "ingest/source.hpp"
#include "ingest/routes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <memory>

namespace davn::pipeline {

namespace fs = std::filesystem;

namespace {

class FcdStreamSink final : public traffic::FcdSink {
public:
    FcdStreamSink(const fs::path& fifo, const fs::path& file, std::shared_ptr<ingest::ByteQueue> tap)
        : m_stream(fifo, file, std::move(tap)) {}

    traffic::Compression compression() const override {
        return {ingest::gzip_library(), ingest::fcd_gzip.level, ingest::fcd_gzip.member_bytes};
    }

    traffic::FcdRecord finish() override {
        auto stored = m_stream.finish();
        traffic::FcdRecord r;
        r.times_ms = std::move(stored.scan.times_ms);
        r.vehicles = std::move(stored.scan.vehicles);
        r.closed = stored.scan.closed;
        r.records = stored.scan.records;
        r.xml_bytes = stored.scan.bytes;
        r.radius_min_m = stored.scan.radius_min_m;
        r.radius_max_m = stored.scan.radius_max_m;
        r.extent = {stored.scan.x_min_m, stored.scan.y_min_m, stored.scan.x_max_m, stored.scan.y_max_m};
        r.sha256 = std::move(stored.sha256);
        r.failure = std::move(stored.failure);
        return r;
    }

private:
    ingest::FcdStream m_stream;
};

// SUMO's files read by ingest/; with a tap, the FCD also goes to a trace's
// parser as it passes.
class SumoReader final : public traffic::RunReader {
public:
    explicit SumoReader(std::shared_ptr<ingest::ByteQueue> tap = nullptr) : m_tap(std::move(tap)) {}

    std::string fcd_attributes() const override { return ingest::fcd_vehicle_attributes; }

    Road road(const fs::path& net) override { return ingest::read_net_road(net); }

    std::optional<std::string> unknown_route_edge(const fs::path& file, const std::set<std::string>& edges) override {
        return ingest::unknown_route_edge(file, edges);
    }

    std::size_t set_types(const fs::path& in, const fs::path& out,
                          const std::function<std::vector<std::string>(std::size_t)>& types) override {
        return ingest::set_vehicle_types(in, out, types);
    }

    std::unique_ptr<traffic::FcdSink> open_fcd(const fs::path& fifo, const fs::path& file) override {
        return std::make_unique<FcdStreamSink>(fifo, file, m_tap);
    }

    std::uint64_t count_collisions(const fs::path& file) override { return ingest::read_collisions(file).rows.size(); }

private:
    std::shared_ptr<ingest::ByteQueue> m_tap;
};

} // namespace

TrafficResult run_traffic(const TrafficOptions& o) {
    TrafficResult result;
    if (o.trace.empty()) {
        SumoReader reader;
        result.run = traffic::run_traffic(o.run, reader);
        return result;
    }
    const auto run = fs::absolute(o.run.run_dir).lexically_normal();
    const auto trace = fs::absolute(o.trace).lexically_normal();
    if (trace == run || trace.string().starts_with((run / "").string()))
        throw UsageError(fmt::format("--trace '{}' lies inside RUN_DIR '{}': put it beside the run", o.trace.string(),
                                     o.run.run_dir.string()));
    auto tap = std::make_shared<ingest::ByteQueue>();
    LiveIngest live(o.trace, o.run.force, o.run.run_dir / traffic::fcd_file_name, tap);
    SumoReader reader(tap);
    result.run = traffic::run_traffic(o.run, reader);
    // A tap whose FCD never came (netconvert failed) learns the run ended;
    // one that was closed keeps its bytes.
    tap->abort(result.run.ok ? std::string("the run ended before its FCD did") : result.run.failure);
    if (result.run.ok) {
        result.trace = live.finish(result.run.run_dir);
        result.trace_read_again = live.read_again();
        result.trace_latency_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - result.run.sumo_ended).count();
    }
    return result;
}

formats::RunRecord run_record(const traffic::RunInputs& inputs) {
    formats::RunRecord out;
    traffic::for_each_run_attribute([&](std::string name, const auto& v) { out.push_back({std::move(name), v}); },
                                    inputs);
    return out;
}

std::optional<traffic::RunInputs> run_inputs(const formats::RunRecord& record, const fs::path& file) {
    if (record.empty()) return std::nullopt;
    const auto find = [&](std::string_view name) {
        return std::find_if(record.begin(), record.end(), [&](const auto& a) { return a.name == name; });
    };
    traffic::RunInputs in;
    // The demand kind is the one whose parameter the record holds.
    for (const auto d : {traffic::Demand::scale, traffic::Demand::rate})
        if (find(traffic::attribute_name(traffic::demand_parameter(d))) != record.end()) in.parameters.demand = d;
    traffic::for_each_run_attribute(
        [&]<class T>(const std::string& name, T& v) {
            const auto it = find(name);
            // Traces made before scenarios (trace-v1) are of the ring and say
            // nothing of it; their replays keep the user's config as it is.
            if (it == record.end() &&
                (name == traffic::scenario_name_attribute || name == traffic::scenario_replay_attribute))
                return;
            if (it == record.end() || !std::holds_alternative<T>(it->value)) {
                throw Error(fmt::format("cannot read the traffic run of '{}': it has no attribute {} of the type "
                                        "this davn reads",
                                        file.string(), name));
            }
            v = std::get<T>(it->value);
        },
        in);
    return in;
}

} // namespace davn::pipeline
