// SPDX-License-Identifier: MIT
#include "traffic/manifest.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "traffic/scenario.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace davn::traffic {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string manifest_text(const Manifest& m) {
    const auto& p = m.inputs.parameters;
    json j;
    j["format"] = manifest_format;
    j["status"] = m.status;
    if (!m.failure.empty()) {
        j["failure"] = m.failure;
    }
    j["davn"] = {{"version", m.davn_version}, {"commit", m.davn_commit}};
    j["sumo"] = {{"version", m.inputs.sumo_version}, {"program", m.sumo_program}, {"exit_status", m.sumo_exit_status}};
    j["netconvert"] = {{"version", m.netconvert_version}, {"program", m.netconvert_program}};
    j["command_line"] = m.command_line;
    j["job"] = m.job;
    j["scenario"] = {{"name", m.inputs.scenario_name},
                     {"sha256", m.inputs.scenario_sha256},
                     {"network", m.network},
                     {"netconvert", m.netconvert_args},
                     {"demand", to_string(p.demand)},
                     {"emergency_types", m.emergency_types},
                     {"replay", m.inputs.scenario_replay}};
    j["parameters"] = parameters_json(p);
    j["parameters"]["step_ms"] = step_ms;
    j["vehicles"] = {{"total", m.vehicles.total},
                     {"ordinary", m.vehicles.ordinary},
                     {"aggressive", m.vehicles.aggressive},
                     {"emergency", m.vehicles.emergency}};
    if (const auto& r = m.recording) {
        j["recording"] = {
            {"timesteps", r->timesteps},
            {"first_time_ms", r->first_time_ms ? json(*r->first_time_ms) : json(nullptr)},
            {"last_time_ms", r->last_time_ms ? json(*r->last_time_ms) : json(nullptr)},
            {"records", r->records},
            {"fcd_decompressed_bytes", r->fcd_decompressed_bytes},
            {"radius_min_m", r->radius_min_m},
            {"radius_max_m", r->radius_max_m},
            {"extent_m", {r->extent.x_min_m, r->extent.y_min_m, r->extent.x_max_m, r->extent.y_max_m}},
        };
    }
    j["collision_records"] = m.collision_records;
    j["clock"] = m.clock;
    if (const auto& c = m.fcd_compression) {
        j["fcd_compression"] = {{"library", c->library}, {"level", c->level}, {"member_bytes", c->member_bytes}};
    }
    j["files"] = m.files;
    return j.dump(2) + "\n";
}

std::string ring_replay_defaults() {
    try {
        return load_scenario(default_scenario_dir()).replay;
    } catch (const Error& e) {
        throw Error(fmt::format("cannot read the ring scenario's replay defaults, which runs made before scenarios "
                                "take: {}",
                                e.what()));
    }
}

Manifest read_manifest(const fs::path& run_dir) {
    const fs::path path = run_dir / "manifest.json";
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        throw Error(fmt::format("cannot use run folder '{}': it has no manifest.json", run_dir.string()));
    }
    json j;
    try {
        j = json::parse(read_file(path));
    } catch (const json::exception& e) {
        throw Error(fmt::format("cannot parse '{}': {}", path.string(), e.what()));
    }
    const auto text = [&](const json& o, const char* key) {
        return o.is_object() && o.contains(key) && o[key].is_string() ? o[key].get<std::string>() : std::string();
    };
    Manifest m;
    m.status = j.is_object() && j.contains("status") && j["status"].is_string() ? text(j, "status") : "(none)";
    if (m.status != "ok") {
        throw Error(fmt::format("cannot use run folder '{}': its manifest says status '{}', not 'ok'",
                                run_dir.string(), m.status));
    }
    const auto format = m.format = text(j, "format");
    if (format != manifest_format && format != manifest_format_v3 && format != manifest_format_v2 &&
        format != manifest_format_v1) {
        throw Error(fmt::format("cannot use run folder '{}': its manifest has format '{}', not '{}'",
                                run_dir.string(), text(j, "format"), manifest_format));
    }
    try {
        m.inputs.parameters = parameters_from_json(j.at("parameters"));
        m.inputs.sumo_version = j.at("sumo").at("version").get<std::string>();
        m.sumo_program = text(j.at("sumo"), "program");
        m.sumo_exit_status = j.at("sumo").value("exit_status", -1);
        const auto& scenario = j.at("scenario");
        m.inputs.scenario_sha256 = scenario.at("sha256").get<std::string>();
        if (format == manifest_format) {
            m.inputs.scenario_name = scenario.at("name").get<std::string>();
            m.inputs.scenario_replay = scenario.at("replay").get<std::string>();
            m.network = scenario.at("network").get<std::string>();
            m.netconvert_args = scenario.at("netconvert").get<std::vector<std::string>>();
            m.emergency_types = scenario.at("emergency_types").get<std::vector<std::string>>();
        } else {
            // Before scenarios every run was of the ring, with its replay defaults.
            m.inputs.scenario_name = "ring";
            m.inputs.scenario_replay = ring_replay_defaults();
            m.network = "plain";
        }
        m.job = j.at("job").get<std::string>();
        m.davn_version = text(j.value("davn", json::object()), "version");
        m.davn_commit = text(j.value("davn", json::object()), "commit");
        m.netconvert_version = text(j.value("netconvert", json::object()), "version");
        m.netconvert_program = text(j.value("netconvert", json::object()), "program");
        m.command_line = j.value("command_line", std::vector<std::string>{});
        const auto v = j.value("vehicles", json::object());
        m.vehicles = {v.value("total", 0), v.value("ordinary", 0), v.value("aggressive", 0), v.value("emergency", 0)};
        if (j.contains("recording") && j["recording"].is_object()) {
            const auto& r = j["recording"];
            Recording rec;
            rec.timesteps = r.value("timesteps", std::uint64_t{0});
            if (r.contains("first_time_ms") && r["first_time_ms"].is_number()) rec.first_time_ms = r["first_time_ms"];
            if (r.contains("last_time_ms") && r["last_time_ms"].is_number()) rec.last_time_ms = r["last_time_ms"];
            rec.records = r.value("records", std::uint64_t{0});
            rec.fcd_decompressed_bytes = r.value("fcd_decompressed_bytes", std::uint64_t{0});
            rec.radius_min_m = r.value("radius_min_m", 0.0);
            rec.radius_max_m = r.value("radius_max_m", 0.0);
            if (r.contains("extent_m") && r["extent_m"].is_array() && r["extent_m"].size() == 4) {
                const auto& e = r["extent_m"];
                rec.extent = {e[0].get<double>(), e[1].get<double>(), e[2].get<double>(), e[3].get<double>()};
            }
            m.recording = rec;
        }
        m.collision_records = j.value("collision_records", std::uint64_t{0});
        m.clock = text(j, "clock");
        if (j.contains("fcd_compression") && j["fcd_compression"].is_object()) {
            const auto& c = j["fcd_compression"];
            m.fcd_compression = Compression{text(c, "library"), c.value("level", 0),
                                            c.value("member_bytes", std::uint64_t{0})};
        }
        m.files = j.value("files", std::map<std::string, std::string>{});
    } catch (const json::exception& e) {
        throw Error(fmt::format("cannot read '{}': {}", path.string(), e.what()));
    }
    return m;
}

} // namespace davn::traffic
