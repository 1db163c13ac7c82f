// SPDX-License-Identifier: MIT
#include "release/describe.hpp"

#include "formats/dataset.hpp"
#include "formats/isolated.hpp"
#include "formats/trace.hpp"
#include "pipeline/isolated.hpp"
#include "pipeline/score.hpp"
#include "pipeline/traffic.hpp"
#include "pipeline/validate.hpp"
#include "release/release.hpp"
#include "traffic/manifest.hpp"

namespace davn::release {

using json = nlohmann::json;

json describe_file(const std::filesystem::path& path) {
    return pipeline::read_isolated_json(path, [&] {
        const auto report = pipeline::validate_file(path);
        json j;
        j["schema_version"] = report.schema_version;
        j["violations"] = json::array();
        for (const auto& v : report.violations) j["violations"].push_back(v.where + ": " + v.what);
        if (!report.violations.empty()) return j;
        j["content_hash"] = report.content_hash;
        if (formats::is_dataset_layout(report.schema_version)) {
            const formats::DatasetReader r(path);
            const auto& i = r.info();
            j["trace_content_hash"] = i.trace_content_hash;
            j["config"] = i.config;
            j["config_sha256"] = i.config_sha256;
            j["davn_version"] = i.davn_version;
            j["davn_commit"] = i.davn_commit;
            j["model_version"] = i.model_version;
            j["seed"] = i.seed;
            j["uavs"] = i.uav_count;
            j["trajectory_source"] = i.trajectory_source;
            const auto score = pipeline::score_dataset(path);
            j["steps"] = score.steps;
            j["score"] = pipeline::score_row(score);
        } else if (formats::is_trace_layout(report.schema_version)) {
            const formats::TraceReader r(path);
            const auto& i = r.info();
            j["manifest_sha256"] = i.source.manifest_sha256;
            j["steps"] = i.step_count;
            j["records"] = i.record_count;
            j["vehicles"] = i.vehicle_count;
            if (const auto run = pipeline::run_inputs(i.traffic, path)) j["traffic"] = traffic::parameters_json(run->parameters);
        }
        return j;
    });
}

} // namespace davn::release
