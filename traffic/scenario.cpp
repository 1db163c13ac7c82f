// SPDX-License-Identifier: MIT
#include "traffic/scenario.hpp"

#include "common/data.hpp"
#include "common/error.hpp"
#include "common/sha256.hpp"
#include "common/text.hpp"
#include "traffic/run.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <sstream>

namespace davn::traffic {

namespace fs = std::filesystem;

std::string_view to_string(NetworkKind k) noexcept {
    switch (k) {
    case NetworkKind::net: return "net";
    case NetworkKind::plain: return "plain";
    case NetworkKind::osm: return "osm";
    }
    return "plain";
}

fs::path default_scenario_dir() { return data_dir() / "scenarios/ring"; }
fs::path default_vtypes_file() { return default_scenario_dir() / "vtypes.add.xml"; }

namespace {

bool ends_with_any(std::string_view name, std::initializer_list<std::string_view> suffixes) {
    return std::any_of(suffixes.begin(), suffixes.end(), [&](auto s) { return name.ends_with(s); });
}

std::vector<std::string> folder_files(const fs::path& dir) {
    std::error_code ec;
    if (fs::is_regular_file(dir, ec)) {
        throw Error(fmt::format("'{}' is a file, not a scenario folder: give the folder that holds it", dir.string()));
    }
    if (!fs::is_directory(dir, ec)) throw Error(fmt::format("cannot find scenario folder '{}'", dir.string()));
    std::vector<std::string> files;
    for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
        const auto name = it->path().filename().string();
        if (name.starts_with(".") || name.ends_with("~")) {
            if (it->is_directory()) it.disable_recursion_pending();
            continue;
        }
        if (!it->is_regular_file()) continue;
        // The entry's own path, a link's too: a linked file is the scenario's
        // under its name in the folder.
        const auto rel = it->path().lexically_relative(dir).generic_string();
        if (rel.empty() || rel.starts_with("..")) {
            throw Error(fmt::format("cannot read scenario folder '{}': '{}' lies outside it", dir.string(),
                                    it->path().string()));
        }
        files.push_back(rel);
    }
    std::sort(files.begin(), files.end());
    return files;
}

// The files of `s` whose names end so, at the folder's top level.
std::vector<std::string> top_level(const std::vector<std::string>& files, std::initializer_list<std::string_view> ends) {
    std::vector<std::string> out;
    for (const auto& f : files)
        if (f.find('/') == std::string::npos && ends_with_any(f, ends)) out.push_back(f);
    return out;
}

std::string quoted_list(const std::vector<std::string>& names) {
    std::vector<std::string> q;
    for (const auto& n : names) q.push_back(fmt::format("'{}'", n));
    return fmt::format("{}", fmt::join(q, ", "));
}

// The network files and their kind: exactly one network.
void find_network(Scenario& s) {
    const auto nets = top_level(s.files, {".net.xml"});
    const auto osms = top_level(s.files, {".osm", ".osm.xml"});
    const auto nods = top_level(s.files, {".nod.xml"});
    const auto edgs = top_level(s.files, {".edg.xml"});
    std::vector<std::string> networks = nets;
    networks.insert(networks.end(), osms.begin(), osms.end());
    if (!nods.empty() || !edgs.empty()) networks.push_back(nods.empty() ? edgs.front() : nods.front());
    const auto folder = s.dir.string();
    if (networks.empty()) {
        throw Error(fmt::format("scenario folder '{}' has no network: give one *.net.xml, a *.nod.xml with an "
                                "*.edg.xml, or one *.osm file",
                                folder));
    }
    if (networks.size() > 1 || nods.size() > 1 || edgs.size() > 1) {
        std::vector<std::string> all = nets;
        all.insert(all.end(), osms.begin(), osms.end());
        all.insert(all.end(), nods.begin(), nods.end());
        all.insert(all.end(), edgs.begin(), edgs.end());
        throw Error(fmt::format("scenario folder '{}' has more than one network ({}): keep one *.net.xml, one "
                                "*.nod.xml with one *.edg.xml, or one *.osm",
                                folder, quoted_list(all)));
    }
    if (!nets.empty()) {
        s.network = NetworkKind::net;
        s.network_files = nets;
    } else if (!osms.empty()) {
        s.network = NetworkKind::osm;
        s.network_files = osms;
    } else {
        if (nods.empty() || edgs.empty()) {
            throw Error(fmt::format("scenario folder '{}' has {} but no {}: a plain network needs both", folder,
                                    nods.empty() ? quoted_list(edgs) : quoted_list(nods),
                                    nods.empty() ? "*.nod.xml" : "*.edg.xml"));
        }
        s.network = NetworkKind::plain;
        s.network_files = {nods.front(), edgs.front()};
        for (const char* end : {".con.xml", ".typ.xml"}) {
            const auto more = top_level(s.files, {end});
            if (more.size() > 1)
                throw Error(fmt::format("scenario folder '{}' has more than one {} ({})", folder, end,
                                        quoted_list(more)));
            s.network_files.insert(s.network_files.end(), more.begin(), more.end());
        }
    }
}

// scenario.toml, read strictly: every key known, every value of its type.
class Description {
public:
    explicit Description(fs::path file) : m_file(std::move(file)) {
        try {
            m_table = toml::parse_file(m_file.string());
        } catch (const toml::parse_error& e) {
            const auto& at = e.source().begin;
            throw Error(fmt::format("{}: {}", file_place(m_file.string(), at.line, at.column), e.description()));
        }
    }

    // Refuses keys outside `known` ("demand.kind"; "replay" takes any table).
    void check_keys(const std::vector<std::string>& known) const {
        m_table.for_each([&](const toml::key& key, const auto& node) { check(std::string(key.str()), node, known); });
    }

    const toml::node* node(std::string_view path) const { return m_table.at_path(path).node(); }

    std::optional<std::string> text(std::string_view path) const {
        const auto node = m_table.at_path(path);
        if (!node) return std::nullopt;
        if (!node.is_string()) fail(path, node.node(), "must be a string");
        return node.value<std::string>();
    }

    std::optional<double> number(std::string_view path) const {
        const auto node = m_table.at_path(path);
        if (!node) return std::nullopt;
        if (!node.is_number()) fail(path, node.node(), "must be a number");
        return node.value<double>();
    }

    std::vector<std::string> texts(std::string_view path) const {
        std::vector<std::string> out;
        const auto node = m_table.at_path(path);
        if (!node) return out;
        const auto* array = node.as_array();
        if (array == nullptr) fail(path, node.node(), "must be a list of strings");
        for (const auto& item : *array) {
            if (!item.is_string()) fail(path, &item, "must be a list of strings");
            out.push_back(*item.value<std::string>());
        }
        return out;
    }

    // The [replay] table as TOML text, or "".
    std::string replay() const {
        const auto node = m_table.at_path("replay");
        if (!node) return {};
        const auto* table = node.as_table();
        if (table == nullptr) fail("replay", node.node(), "must be a table of replay config keys");
        std::ostringstream out;
        out << toml::toml_formatter(*table, toml::format_flags::none);
        return out.str() + "\n";
    }

    [[noreturn]] void fail(std::string_view path, const toml::node* node, std::string_view rule) const {
        const auto& at = node->source().begin;
        throw Error(fmt::format("{}: invalid value for '{}': {}", file_place(m_file.string(), at.line, at.column),
                                path, rule));
    }

private:
    void check(const std::string& key, const toml::node& node, const std::vector<std::string>& known) const {
        if (key == "replay") return;
        if (const auto* t = node.as_table()) {
            t->for_each([&](const toml::key& k, const auto& n) { check(key + "." + std::string(k.str()), n, known); });
            return;
        }
        if (std::find(known.begin(), known.end(), key) != known.end()) return;
        const auto& at = node.source().begin;
        const auto hint = did_you_mean(key, known);
        throw Error(fmt::format("{}: unknown scenario key '{}'{}", file_place(m_file.string(), at.line, at.column),
                                key, hint));
    }

    fs::path m_file;
    toml::table m_table;
};

const std::vector<std::string>& description_keys() {
    static const std::vector<std::string> keys = {
        "name", "description", "demand.kind", "demand.loop", "demand.length_km", "vehicles.ordinary",
        "vehicles.aggressive", "vehicles.emergency", "vehicles.emergency_types", "netconvert.options",
    };
    return keys;
}

// netconvert's inputs for the scenario's network kind, then the scenario's
// own options, then the output.
std::vector<std::string> netconvert_args(const Scenario& s, const std::vector<std::string>& options) {
    std::vector<std::string> args;
    const auto in = [](const std::string& f) { return "scenario/" + f; };
    if (s.network == NetworkKind::net) return args;
    if (s.network == NetworkKind::plain) {
        for (const auto& f : s.network_files) {
            const char* flag = f.ends_with(".nod.xml")   ? "--node-files"
                               : f.ends_with(".edg.xml") ? "--edge-files"
                               : f.ends_with(".con.xml") ? "--connection-files"
                                                         : "--type-files";
            args.insert(args.end(), {flag, in(f)});
        }
    } else {
        // SUMO's own OSM type map and the usual clean-up of OSM data
        // (SUMO's netconvert OSM import guide).
        args = {"--osm-files", in(s.network_files.front()),
                "--type-files", "${SUMO_HOME}/data/typemap/osmNetconvert.typ.xml",
                "--keep-edges.by-vclass", "passenger",
                "--remove-edges.isolated", "true",
                "--geometry.remove", "true",
                "--roundabouts.guess", "true",
                "--ramps.guess", "true",
                "--junctions.join", "true",
                "--tls.guess-signals", "true",
                "--tls.discard-simple", "true",
                "--tls.join", "true"};
    }
    args.insert(args.end(), options.begin(), options.end());
    args.insert(args.end(), {"--output-file", network_file_name});
    return args;
}

std::string scenario_sha256(const Scenario& s) {
    Sha256 h;
    h.update(std::string_view("davn scenario v1\n"));
    for (const auto& f : s.files) h.update(fmt::format("{} {}\n", f, sha256_file(s.dir / f)));
    h.update(std::string_view("netconvert"));
    for (const auto& a : s.netconvert_args) h.update(fmt::format(" {}", a));
    h.update(std::string_view("\n"));
    if (uses_default_vtypes(s)) h.update(fmt::format("vtypes {}\n", sha256_file(default_vtypes_file())));
    return h.hex_digest();
}

} // namespace

std::string legacy_ring_hash(const fs::path& dir) {
    Sha256 h;
    h.update(std::string_view("davn ring scenario\n"));
    for (const char* name : {"ring.nod.xml", "ring.edg.xml", "vtypes.add.xml"}) {
        const fs::path p = dir / name;
        std::error_code ec;
        if (!fs::is_regular_file(p, ec)) throw Error(fmt::format("cannot find scenario file '{}'", p.string()));
        h.update(fmt::format("{} {}\n", name, sha256_file(p)));
    }
    h.update(std::string_view("netconvert --node-files scenario/ring.nod.xml --edge-files scenario/ring.edg.xml "
                              "--offset.disable-normalization true --no-internal-links true --no-turnarounds true "
                              "--output-file ring.net.xml\n"));
    return h.hex_digest();
}

bool uses_default_vtypes(const Scenario& s) { return s.additional_files.empty() && s.demand != Demand::scale; }

Scenario load_scenario(const fs::path& dir) {
    Scenario s;
    s.dir = dir;
    s.files = folder_files(dir);
    find_network(s);
    // Named by its content, not its folder: a run's copy of it (RUN_DIR/scenario)
    // has the same name.
    s.name = s.network_files.front();
    for (const char* end : {".net.xml", ".nod.xml", ".osm.xml", ".osm"})
        if (s.name.ends_with(end)) s.name.resize(s.name.size() - std::strlen(end));
    s.route_files = top_level(s.files, {".rou.xml"});
    s.additional_files = top_level(s.files, {".add.xml"});
    s.demand = s.route_files.empty() ? Demand::rate : Demand::scale;

    std::vector<std::string> options;
    if (std::find(s.files.begin(), s.files.end(), scenario_file_name) != s.files.end()) {
        const Description d(dir / scenario_file_name);
        d.check_keys(description_keys());
        if (auto v = d.text("name")) s.name = *v;
        if (auto v = d.text("description")) s.description = *v;
        if (auto v = d.text("demand.kind")) {
            const std::map<std::string, Demand, std::less<>> kinds = {
                {"density", Demand::density}, {"scale", Demand::scale}, {"rate", Demand::rate}};
            const auto it = kinds.find(*v);
            if (it == kinds.end()) {
                d.fail("demand.kind", d.node("demand.kind"), "must be \"density\", \"scale\" or \"rate\"");
            }
            s.demand = it->second;
        }
        s.loop_edges = d.texts("demand.loop");
        s.loop_length_km = d.number("demand.length_km");
        if (s.loop_length_km && !(*s.loop_length_km > 0.0 && std::isfinite(*s.loop_length_km)))
            d.fail("demand.length_km", d.node("demand.length_km"), "must be a length in km above 0");
        if (auto v = d.text("vehicles.ordinary")) s.vehicle_types.ordinary = *v;
        if (auto v = d.text("vehicles.aggressive")) s.vehicle_types.aggressive = *v;
        if (auto v = d.text("vehicles.emergency")) s.vehicle_types.emergency = *v;
        s.emergency_types = d.texts("vehicles.emergency_types");
        options = d.texts("netconvert.options");
        s.replay = d.replay();
    }
    const auto where = (dir / scenario_file_name).string();
    if (s.demand == Demand::density && s.loop_edges.empty()) {
        throw Error(fmt::format("scenario '{}' takes its demand by density but '{}' names no loop: give "
                                "demand.loop = [\"EDGE\", ...], the closed loop its vehicles circulate on",
                                dir.string(), where));
    }
    if (s.demand == Demand::scale && s.route_files.empty()) {
        throw Error(fmt::format("scenario '{}' takes its demand from its routes (demand.kind = \"scale\") but "
                                "has no *.rou.xml",
                                dir.string()));
    }
    if (s.network == NetworkKind::net && !options.empty()) {
        throw Error(fmt::format("'{}' gives netconvert.options, but the scenario's network '{}' is used as it is",
                                where, s.network_files.front()));
    }
    s.netconvert_args = netconvert_args(s, options);
    s.sha256 = scenario_sha256(s);
    return s;
}

void check_demand(const Scenario& s, const std::vector<std::string>& given) {
    const auto& takes = demand_parameter(s.demand);
    const auto named = [&](const ParameterInfo& info) {
        return std::find(given.begin(), given.end(), info.name) != given.end();
    };
    const auto check_foreign = [&](const ParameterInfo& info) {
        if (named(info) && !applies(info, s.demand)) {
            // A share has no place where the scenario's routes bring their own types.
            if (info.demands != static_cast<unsigned>(Demand::density) &&
                info.demands != static_cast<unsigned>(Demand::scale) && info.demands != static_cast<unsigned>(Demand::rate))
                throw UsageError(fmt::format("--{} does not apply to scenario '{}' ('{}'), whose demand is by {}: "
                                             "its routes' vehicle types say which vehicles are of which kind",
                                             info.name, s.name, s.dir.string(), to_string(s.demand)));
            throw UsageError(fmt::format("--{} does not apply to scenario '{}' ('{}'), whose demand is by {}: "
                                         "give --{}",
                                         info.name, s.name, s.dir.string(), to_string(s.demand), takes.name));
        }
    };
    const auto check_missing = [&](const ParameterInfo& info) {
        if (!named(info) && info.required && applies(info, s.demand)) {
            if (&info != &takes) throw UsageError(fmt::format("missing --{}", info.name));
            throw UsageError(fmt::format("missing --{}: scenario '{}' ('{}') takes its demand by {}", info.name,
                                         s.name, s.dir.string(), to_string(s.demand)));
        }
    };
    const Parameters any;
    for_each_parameter([&](const ParameterInfo& info, const auto&) { check_foreign(info); }, any);
    for_each_parameter([&](const ParameterInfo& info, const auto&) { check_missing(info); }, any);
}

std::vector<LoopEdge> loop_on_road(const Scenario& s, const Road& road) {
    std::vector<LoopEdge> loop;
    for (const auto& id : s.loop_edges) {
        LoopEdge e{id, 0.0, 0};
        for (const auto& l : road.lanes) {
            if (l.edge != id) continue;
            if (l.index == 0) e.length_m = l.length_m;
            ++e.lanes;
        }
        if (e.lanes == 0 || !(e.length_m > 0.0)) {
            throw Error(fmt::format("the network of scenario '{}' has no edge '{}', which demand.loop in '{}' names",
                                    s.name, id, (s.dir / scenario_file_name).string()));
        }
        loop.push_back(std::move(e));
    }
    return loop;
}

} // namespace davn::traffic
