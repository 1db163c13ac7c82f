// SPDX-License-Identifier: MIT
#include "release/metadata.hpp"

#include "common/files.hpp"
#include "release/croissant.hpp"
#include "common/sha256.hpp"
#include "common/text.hpp"
#include "formats/dataset.hpp"
#include "formats/layout.hpp"
#include "formats/trace.hpp"
#include "models/version.hpp"
#include "traffic/parameters.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace davn::release {

namespace fs = std::filesystem;
using json = nlohmann::json;

using namespace detail;

namespace {

struct License {
    const char* id;
    const char* name;
    const char* uri;
};
constexpr License licenses[] = {
    {"CC-BY-4.0", "Creative Commons Attribution 4.0 International", "https://creativecommons.org/licenses/by/4.0/legalcode"},
    {"CC-BY-SA-4.0", "Creative Commons Attribution Share Alike 4.0 International",
     "https://creativecommons.org/licenses/by-sa/4.0/legalcode"},
    {"CC0-1.0", "Creative Commons Zero v1.0 Universal", "https://creativecommons.org/publicdomain/zero/1.0/legalcode"},
    {"ODbL-1.0", "Open Data Commons Open Database License v1.0", "https://opendatacommons.org/licenses/odbl/1-0/"},
};
const License* known_license(const std::string& id) {
    for (const auto& l : licenses) {
        if (id == l.id) return &l;
    }
    return nullptr;
}

// The runs' scenarios and the amounts of their demand: "scenario 'ring'
// (10, 25 veh/km)", in name order.
std::string scenarios_text(const ReleaseRecord& r) {
    std::map<std::string, std::pair<const traffic::Parameters*, std::set<double>>> by_scenario;
    for (const auto& run : r.runs) {
        auto& [example, amounts] = by_scenario[run.inputs.scenario_name];
        example = &run.inputs.parameters;
        amounts.insert(traffic::demand_amount(run.inputs.parameters));
    }
    std::string out;
    for (const auto& [name, seen] : by_scenario) {
        const auto& info = traffic::demand_parameter(seen.first->demand);
        std::string amounts;
        for (const auto v : seen.second) amounts += (amounts.empty() ? "" : ", ") + traffic::value_text(v);
        const auto unit = info.unit == "1" ? std::string() : " " + std::string(info.unit);
        out += fmt::format("{}'{}' ({} {}{})", out.empty() ? "" : ", ", name, info.name, amounts, unit);
    }
    return out;
}

} // namespace

namespace detail {

Creator creator(const std::string& s) {
    const auto comma = s.find(',');
    if (comma == std::string::npos) return {s, "", ""};
    return {s, trim(s.substr(0, comma)), trim(s.substr(comma + 1))};
}

std::string license_uri(const std::string& spdx) {
    const auto* l = known_license(spdx);
    return l ? l->uri : "";
}

std::string title(const ReleaseRecord& r) { return fmt::format("{} {}", r.name, r.version); }

std::string abstract(const ReleaseRecord& r) {
    const auto scenarios = scenarios_text(r);
    return fmt::format(
        "Machine-learning datasets for placing UAVs (drones) over a highway: {} datasets of the observations of "
        "each UAV every 0.4 s (position, vehicles served, mean request delay, energy, risky and blocking time) and "
        "the collisions, replayed by davn over {} recorded SUMO traffic traces{} with ordinary, aggressive and "
        "emergency vehicles. Following the technical report \"{}\" ({} {}, {}). With the traces, SUMO runs and "
        "configs that made them, so that every dataset can be checked and regenerated.",
        r.datasets.size(), r.traces.size(), scenarios.empty() ? "" : " of the davn scenarios " + scenarios,
        report_title, report_author_given, report_author_family, report_year);
}

std::vector<BagEntry> bag_contents(const ReleaseRecord& r) {
    std::vector<BagEntry> out{
        {"`data/datasets/NAME.h5`", "data/datasets/",
         fmt::format("the datasets, HDF5 layout `{}`", formats::dataset_layout)},
        {"`data/configs/NAME.toml`", "data/configs/", "the effective replay configuration of each dataset"},
        {"`data/traces/NAME.h5`", "data/traces/",
         fmt::format("the traffic traces they were replayed from, HDF5 layout `{}` (stored compressed)",
                     formats::trace_layout)},
        {"`data/runs/NAME/`", "data/runs/",
         std::string("each SUMO run: scenario, network, routes, collisions, logs, manifest") +
             ((r.runs.empty() || r.runs.front().fcd) ? ", FCD (`fcd.xml.gz`)" : " (the FCD is left out)")},
    };
    if (!r.sweep_files.empty()) {
        out.push_back({"`data/sweep/`", "data/sweep/", "the sweep file and its index, as `davn sweep` ran them"});
    }
    out.push_back({"`data/release.json`", "data/release.json", "this release's record of every file (read by `davn verify`)"});
    out.push_back({"`CITATION.cff`, `datacite.json`", "", "citation metadata (CFF 1.2, DataCite 4)"});
    out.push_back({"`provenance.json`", "", "how every file was made (W3C PROV-JSON)"});
    out.push_back({"`croissant.json`", "",
                   "machine-learning metadata (Croissant 1.0 with its Responsible-AI fields): every payload file "
                   "with its sha256, the scores, the sweep's index and the features as record sets"});
    return out;
}

std::vector<Feature> features() {
    const auto& obs = formats::layout(formats::dataset_layout).dataset("/observations");
    const auto names = formats::feature_names();
    std::vector<Feature> out;
    for (std::size_t f = 0; f < names.size(); ++f) {
        out.push_back({names[f], f < obs.units_list.size() ? obs.units_list[f] : "",
                       f < obs.meanings.size() ? obs.meanings[f] : ""});
    }
    return out;
}

std::vector<std::string> known_limits(const ReleaseRecord& r, const fs::path& bag) {
    std::vector<std::string> out;
    double max_delay = 0.0, max_miss = 0.0;
    bool any_delay = false;
    for (const auto& d : r.datasets) {
        if (d.score.value("mean_delay_s", json()).is_number()) {
            max_delay = std::max(max_delay, d.score.at("mean_delay_s").get<double>());
            any_delay = true;
        }
        if (d.score.value("deadline_miss_share", json()).is_number()) {
            max_miss = std::max(max_miss, d.score.at("deadline_miss_share").get<double>());
        }
    }
    std::set<std::string> deadlines;
    for (const auto& d : r.datasets) {
        const auto values = config_values(read_file(bag / config_path(d)));
        if (const auto it = values.find("delay.deadline_s"); it != values.end()) deadlines.insert(it->second);
    }
    if (any_delay) {
        out.push_back(fmt::format(
            "Delay: the largest mean request delay of any dataset here is {:.3g} us{}; the share of requests over "
            "the deadline ({} s) is at most {:.3g}. With these parameters the queue hardly binds: delay carries "
            "little signal, and in seconds its values are so small that learners with absolute tolerances stop "
            "early (scale it, e.g. to microseconds).",
            max_delay * 1e6, max_delay < 1e-6 ? " (under a microsecond)" : "",
            deadlines.empty() ? std::string("?") : *deadlines.begin(), max_miss));
    }
    out.push_back("Energy is nearly all propulsion (D16, D17): the radio's D2V and D2D energies are joules per hour "
                  "against hundreds of kilojoules of flight.");
    out.push_back("Traffic does not react to the UAVs; each trace is of one scenario's road (its lanes are in the "
                  "trace, D31); coverage is a horizontal radius (D8), and a vehicle is served by the in-range UAV of "
                  "best SINR.");
    out.push_back("The report leaves parts of the model open or gets them wrong; davn's reading of each equation "
                  "(D1-D30) and every departure from the report are listed in its `docs/MODEL.md`.");
    out.push_back("Traces depend on the SUMO version; a regeneration from scratch with another SUMO gives other "
                  "traffic.");
    return out;
}

} // namespace detail

namespace {

std::string yaml_quote(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

// Every key of a config as "table.key" -> its TOML value text.
// A config value as a person reads it: numbers in their shortest exact
// form (0.2, not TOML's 0.20000000000000001).
std::string value_text(const toml::node& v) {
    if (const auto* d = v.as_floating_point()) return fmt::format("{}", d->get());
    if (const auto* i = v.as_integer()) return fmt::format("{}", static_cast<double>(i->get()));
    if (const auto* t = v.as_string()) return t->get();
    if (const auto* a = v.as_array()) {
        std::string s = "[";
        for (std::size_t i = 0; i < a->size(); ++i) s += (i ? ", " : "") + value_text(*a->get(i));
        return s + "]";
    }
    std::ostringstream s;
    v.visit([&](const auto& x) { s << x; });
    return s.str();
}


std::string number(const json& v, const char* format = "{:.4g}") {
    return v.is_number() ? fmt::format(fmt::runtime(format), v.get<double>()) : "-";
}

std::string run_command(const RunRecord& run) {
    return fmt::format("davn traffic {} -o {}", fmt::join(traffic::command_args(run.inputs.parameters), " "),
                       run_path(run));
}

} // namespace

std::map<std::string, std::string> config_values(const std::string& text) {
    std::map<std::string, std::string> out;
    const auto t = toml::parse(text);
    const std::function<void(const toml::table&, const std::string&)> walk = [&](const toml::table& tab,
                                                                                  const std::string& prefix) {
        for (const auto& [k, v] : tab) {
            const auto key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
            if (const auto* sub = v.as_table()) {
                walk(*sub, key);
            } else {
                out[key] = value_text(v);
            }
        }
    };
    walk(t, "");
    return out;
}

// --- README.md -----------------------------------------------------------------

std::string datasheet(const ReleaseRecord& r, const fs::path& bag) {
    std::string o;
    o += fmt::format("# {}\n\n{}\n\n", title(r), abstract(r));
    o += fmt::format("Released {} by {}; made with davn {} ({}). License: {}.\n\n", r.date,
                     [&] {
                         std::string c;
                         for (const auto& x : r.creators) c += (c.empty() ? "" : "; ") + x;
                         return c;
                     }(),
                     r.davn_version, r.davn_commit, r.license);

    o += "## Contents\n\nThis folder is a BagIt bag (RFC 8493): the payload under `data/`, checksummed in "
         "`manifest-sha256.txt`, and tag files beside it.\n\n";
    o += "| path | what |\n|---|---|\n";
    for (const auto& e : bag_contents(r)) o += fmt::format("| {} | {} |\n", e.shown, e.what);
    o += "\n";

    o += "## Datasets\n\n";
    o += "| dataset | scenario | demand | traffic seed | trajectories | steps | UAVs | coverage | mean delay (us) | "
         "content hash |\n|---|---|---:|---:|---|---:|---:|---:|---:|---|\n";
    for (const auto& d : r.datasets) {
        const auto* run = r.run_of(r.trace(d.trace));
        o += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} | {} | {} | `{}` |\n", d.name,
                         run ? run->inputs.scenario_name : "-",
                         run ? traffic::demand_text(run->inputs.parameters) : "-",
                         run ? traffic::value_text(run->inputs.parameters.seed) : "-", d.trajectory_source, d.steps,
                         d.uavs, number(d.score.value("coverage", json())),
                         d.score.value("mean_delay_s", json()).is_number()
                             ? fmt::format("{:.3f}", d.score.at("mean_delay_s").get<double>() * 1e6)
                             : "-",
                         d.content_hash);
    }
    o += "\nThe content hash (root attribute `content_hash`) covers every value and every attribute that means "
         "something, not the provenance (the davn build, the source files' names and sha256): equal content gives "
         "an equal hash, whichever davn build wrote the file and whenever SUMO ran. `davn validate FILE` "
         "recomputes it.\n\n";

    const auto& layout = formats::layout(formats::dataset_layout);
    o += "## Features\n\n`/observations` [T, U, F] float64 holds, for every step (`/time`, s) and UAV (`/uav`), "
         "these features (`/feature`):\n\n| # | feature | unit | meaning |\n|---:|---|---|---|\n";
    const auto all = features();
    for (std::size_t f = 0; f < all.size(); ++f) {
        o += fmt::format("| {} | `{}` | {} | {} |\n", f, all[f].name, all[f].unit, all[f].meaning);
    }
    o += "\nThe terms behind them, per step [T] or per step and UAV [T, U]:\n\n| dataset | unit | meaning |\n"
         "|---|---|---|\n";
    for (const auto& ds : layout.datasets) {
        if (!ds.path.starts_with("/details/") && ds.path != "/collisions") continue;
        // A group's copy of a coordinate (dataset-v2's /details/time) is no term.
        if (ds.dims.size() == 1 && ds.path.ends_with("/" + ds.dims[0])) continue;
        o += fmt::format("| `{}` | {} | {} |\n", ds.path, ds.units, ds.long_name);
    }
    o += fmt::format("\nMeans over zero served vehicles are NaN (mask on `vehicles` = 0). The decisions D1-D30 and "
                     "every equation are in davn's `docs/MODEL.md`; the layout in its `docs/DATASET.md` and "
                     "`schemas/{}.json`.\n\n",
                     formats::dataset_layout);

    o += "## How it was produced\n\n";
    std::set<std::string> sumo, builds;
    for (const auto& run : r.runs) sumo.insert(run.inputs.sumo_version);
    for (const auto& d : r.datasets) builds.insert(fmt::format("davn {} ({}), model version {}", d.davn_version,
                                                               d.davn_commit, d.model_version));
    for (const auto& s : sumo) o += fmt::format("- Traffic: {}, on the scenario stored in each run's `scenario/` "
                                                "folder (docs/SCENARIOS.md).\n", s);
    for (const auto& b : builds) o += fmt::format("- Datasets: {}.\n", b);
    if (!r.runs.empty()) {
        // One column per traffic parameter, then what the run made.
        std::string head = "\n| run |", rule = "|---|";
        traffic::for_each_parameter(
            [&](const traffic::ParameterInfo& info, const auto&) {
                head += fmt::format(" {} |", info.heading);  // "-" below where it does not apply
                rule += "---:|";
            },
            traffic::Parameters{});
        o += head + " vehicles | steps |\n" + rule + "---:|---:|\n";
        for (const auto& run : r.runs) {
            const TraceRecord* t = nullptr;
            for (const auto& x : r.traces) {
                if (x.run == run.name) t = &x;
            }
            o += fmt::format("| `{}` |", run.name);
            traffic::for_each_parameter(
                [&](const traffic::ParameterInfo& info, const auto& v) {
                    const bool applies = traffic::applies(info, run.inputs.parameters.demand);
                    o += fmt::format(" {} |", applies ? traffic::value_text(v) : "-");
                },
                run.inputs.parameters);
            o += fmt::format(" {} | {} |\n", t ? t->vehicles : 0, t ? t->steps : 0);
        }
    }
    // Replay parameters: those every dataset shares, then those that vary.
    std::map<std::string, std::map<std::string, std::string>> values;  // key -> dataset -> value
    for (const auto& d : r.datasets) {
        for (const auto& [k, v] : config_values(read_file(bag / config_path(d)))) values[k][d.name] = v;
    }
    std::vector<std::string> varying;
    o += "\nReplay parameters every dataset shares (keys of davn's config, `docs/MODEL.md`):\n\n| key | value |\n"
         "|---|---|\n";
    for (const auto& [k, per] : values) {
        std::set<std::string> distinct;
        for (const auto& [d, v] : per) distinct.insert(v);
        if (distinct.size() == 1 && per.size() == r.datasets.size()) o += fmt::format("| `{}` | `{}` |\n", k, *distinct.begin());
        else varying.push_back(k);
    }
    if (!varying.empty()) {
        o += "\nAnd those that vary:\n\n| dataset |";
        for (const auto& k : varying) o += fmt::format(" `{}` |", k);
        o += "\n|---|";
        for (std::size_t i = 0; i < varying.size(); ++i) o += "---|";
        o += "\n";
        for (const auto& d : r.datasets) {
            o += fmt::format("| `{}` |", d.name);
            for (const auto& k : varying) {
                const auto& per = values[k];
                const auto it = per.find(d.name);
                o += fmt::format(" `{}` |", it == per.end() ? "" : it->second);
            }
            o += "\n";
        }
    }
    o += "\nEach file was made by one command (the full list is in `provenance.json`):\n\n```sh\n";
    if (!r.runs.empty()) o += run_command(r.runs.front()) + "\n";
    if (!r.traces.empty()) {
        const auto& t = r.traces.front();
        o += fmt::format("davn ingest {} -o {}\n", t.run ? run_path(*r.run_of(t)) : "FCD.xml.gz", trace_path(t));
    }
    if (!r.datasets.empty()) {
        const auto& d = r.datasets.front();
        o += fmt::format("davn replay {} --config {} -o {}\n", trace_path(r.trace(d.trace)), config_path(d),
                         dataset_path(d));
    }
    o += "```\n\n";

    o += "## Loading\n\nWith h5py and numpy (Debian: python3-h5py):\n\n```python\nimport h5py\n"
         "with h5py.File(\"data/datasets/" +
         (r.datasets.empty() ? std::string("NAME") : r.datasets.front().name) +
         ".h5\") as f:\n"
         "    obs = f[\"observations\"][...]            # [T, U, F]\n"
         "    names = [s.decode() for s in f[\"feature\"][...]]\n"
         "    time, uav = f[\"time\"][...], f[\"uav\"][...]\n"
         "    config = f.attrs[\"config\"]                # the effective config, TOML\n```\n\n"
         "As an xarray DataArray (python3-xarray):\n\n```python\nimport xarray as xr\n"
         "da = xr.DataArray(obs, dims=(\"time\", \"uav\", \"feature\"),\n"
         "                  coords={\"time\": time, \"uav\": uav, \"feature\": names})\n"
         "delay_us = da.sel(feature=\"mean_delay\") * 1e6   # seconds are tiny numbers: scale before fitting\n```\n\n";

    o += "## Verifying and regenerating\n\nFrom this folder, without davn:\n\n```sh\nsha256sum -c "
         "manifest-sha256.txt\nsha256sum -c tagmanifest-sha256.txt\n```\n\nWith davn:\n\n```sh\n"
         "davn verify .                          # checksums, layouts, and each dataset against its trace and config\n"
         "davn verify . --regenerate             # replay every dataset from its stored trace and config\n"
         "davn verify . --regenerate=scratch     # rerun SUMO from each stored run, then ingest and replay\n```\n\n"
         "A replay by the same davn build gives the same bytes; another build gives the same content hash unless "
         "the model changed (the model version, recorded in each dataset, says so). SUMO runs are deterministic "
         "for a seed and a SUMO version: a rerun with the same SUMO gives traces with the same content hash.\n\n";

    o += "## Known limits\n\n";
    for (const auto& l : known_limits(r, bag)) o += "- " + l + "\n";
    return o;
}

// --- CITATION.cff ------------------------------------------------------------------

std::string citation_cff(const ReleaseRecord& r) {
    std::string o = "cff-version: 1.2.0\n";
    o += "message: \"If you use this dataset, please cite it as below.\"\n";
    o += "type: dataset\n";
    o += "title: " + yaml_quote(title(r)) + "\n";
    o += "version: " + yaml_quote(r.version) + "\n";
    o += "date-released: " + yaml_quote(r.date) + "\n";
    o += "license: " + yaml_quote(r.license) + "\n";
    o += "abstract: " + yaml_quote(abstract(r)) + "\n";
    o += "authors:\n";
    for (const auto& c : r.creators) {
        const auto cr = creator(c);
        if (cr.person()) {
            o += "  - family-names: " + yaml_quote(cr.family) + "\n    given-names: " + yaml_quote(cr.given) + "\n";
        } else {
            o += "  - name: " + yaml_quote(cr.name) + "\n";
        }
    }
    o += "keywords:\n";
    for (const auto* k : keywords) o += fmt::format("  - {}\n", k);
    o += "references:\n";
    o += "  - type: report\n    title: " + yaml_quote(report_title) + "\n    authors:\n      - family-names: " +
         yaml_quote(report_author_family) + "\n        given-names: " + yaml_quote(report_author_given) +
         "\n    institution:\n      name: " + yaml_quote(report_publisher) + "\n    year: " + report_year + "\n";
    o += "  - type: conference-paper\n    title: \"Microscopic Traffic Simulation using SUMO\"\n    doi: " +
         yaml_quote(sumo_doi) + "\n    authors:\n      - family-names: \"Lopez\"\n        given-names: \"Pablo Alvarez\"\n"
         "    year: 2018\n";
    return o;
}

// --- datacite.json -------------------------------------------------------------------

std::string datacite_json(const ReleaseRecord& r) {
    json creators = json::array();
    for (const auto& c : r.creators) {
        const auto cr = creator(c);
        if (cr.person()) {
            creators.push_back({{"name", cr.family + ", " + cr.given},
                                {"nameType", "Personal"},
                                {"givenName", cr.given},
                                {"familyName", cr.family}});
        } else {
            creators.push_back({{"name", cr.name}, {"nameType", "Organizational"}});
        }
    }
    json rights = {{"rightsIdentifier", r.license}, {"rightsIdentifierScheme", "SPDX"},
                   {"schemeUri", "https://spdx.org/licenses/"}};
    if (const auto* l = known_license(r.license)) {
        rights["rights"] = l->name;
        rights["rightsUri"] = l->uri;
    } else {
        rights["rights"] = r.license;
    }
    std::uintmax_t sets = r.datasets.size();
    json attributes = {
        // The DOI is assigned when the release is deposited: "(:tba)" marks it as to be announced.
        {"identifiers", {{{"identifier", "(:tba)"}, {"identifierType", "DOI"}}}},
        {"creators", creators},
        {"titles", {{{"title", title(r)}}}},
        {"publisher", r.publisher},
        {"publicationYear", r.date.substr(0, 4)},
        {"types", {{"resourceTypeGeneral", "Dataset"}, {"resourceType", "UAV observations over simulated traffic"}}},
        {"version", r.version},
        {"dates", {{{"date", r.date}, {"dateType", "Issued"}}}},
        {"rightsList", {rights}},
        {"descriptions",
         {{{"description", abstract(r)}, {"descriptionType", "Abstract"}},
          {{"description", fmt::format("{} HDF5 datasets (layout {}) with their traces ({}), SUMO runs "
                                       "and configs, made with davn {}; see README.md.",
                                       sets, formats::dataset_layout, formats::trace_layout, r.davn_version)},
           {"descriptionType", "TechnicalInfo"}}}},
        {"formats", {"application/x-hdf5", "application/json", "text/plain"}},
        {"subjects", {{{"subject", "UAV placement"}}, {{"subject", "vehicular networks"}}, {{"subject", "SUMO"}}}},
        {"relatedIdentifiers",
         {{{"relatedIdentifier", sumo_doi}, {"relatedIdentifierType", "DOI"}, {"relationType", "IsCompiledBy"}}}},
        // The report has no identifier: DataCite 4.4's relatedItems describe it.
        {"relatedItems",
         {{{"relatedItemType", "Report"},
           {"relationType", "IsDocumentedBy"},
           {"titles", {{{"title", report_title}}}},
           {"creators", {{{"name", std::string(report_author_family) + ", " + report_author_given},
                          {"nameType", "Personal"},
                          {"givenName", report_author_given},
                          {"familyName", report_author_family}}}},
           {"publicationYear", report_year},
           {"publisher", report_publisher}}}},
        {"schemaVersion", "http://datacite.org/schema/kernel-4"},
    };
    return json({{"data", {{"type", "dois"}, {"attributes", attributes}}}}).dump(2) + "\n";
}

// --- provenance.json ------------------------------------------------------------------

std::string provenance_json(const ReleaseRecord& r, const fs::path& bag) {
    json entity = json::object(), activity = json::object(), agent = json::object();
    json generated = json::object(), used = json::object(), associated = json::object(), derived = json::object();
    std::size_t n = 0;
    const auto id = [](const std::string& path) { return "bag:" + path; };
    const auto relation = [&](json& group, json value) { group[fmt::format("_:r{}", ++n)] = std::move(value); };
    const auto davn_agent = [&](const std::string& version, const std::string& commit) {
        const auto a = fmt::format("davn:davn-{}-{}", version, commit);
        agent[a] = {{"prov:type", "prov:SoftwareAgent"}, {"prov:label", "davn " + version}, {"davn:version", version},
                    {"davn:commit", commit}};
        return a;
    };
    for (const auto& run : r.runs) {
        const auto e = id(run_path(run));
        entity[e] = {{"prov:type", "davn:TrafficRun"},
                     {"davn:job", run.job},
                     {"davn:manifest_sha256", sha256_file(bag / run_path(run) / "manifest.json")},
                     {"davn:scenario_sha256", run.inputs.scenario_sha256}};
        const auto act = "bag:activity/traffic/" + run.name;
        activity[act] = {{"prov:type", "davn:traffic"}, {"davn:command", run_command(run)}};
        const auto sumo = "davn:sumo-" + sha256_hex(run.inputs.sumo_version).substr(0, 12);
        agent[sumo] = {{"prov:type", "prov:SoftwareAgent"}, {"prov:label", run.inputs.sumo_version}};
        relation(generated, {{"prov:entity", e}, {"prov:activity", act}});
        relation(associated, {{"prov:activity", act}, {"prov:agent", sumo}});
    }
    for (const auto& t : r.traces) {
        const auto e = id(trace_path(t));
        entity[e] = {{"prov:type", "davn:Trace"},
                     {"davn:schema_version", formats::trace_layout},
                     {"davn:sha256", sha256_file(bag / trace_path(t))},
                     {"davn:content_hash", t.content_hash}};
        const auto act = "bag:activity/ingest/" + t.name;
        const auto* run = r.run_of(t);
        activity[act] = {{"prov:type", "davn:ingest"},
                         {"davn:command", fmt::format("davn ingest {} -o {}", run ? run_path(*run) : "FCD",
                                                      trace_path(t))}};
        relation(generated, {{"prov:entity", e}, {"prov:activity", act}});
        if (run) {
            relation(used, {{"prov:activity", act}, {"prov:entity", id(run_path(*run))}});
            relation(derived, {{"prov:generatedEntity", e}, {"prov:usedEntity", id(run_path(*run))}});
        }
    }
    for (const auto& d : r.datasets) {
        const auto e = id(dataset_path(d)), c = id(config_path(d)), t = id(trace_path(r.trace(d.trace)));
        entity[c] = {{"prov:type", "davn:Config"}, {"davn:sha256", sha256_file(bag / config_path(d))}};
        entity[e] = {{"prov:type", "davn:Dataset"},
                     {"davn:schema_version", formats::dataset_layout},
                     {"davn:sha256", sha256_file(bag / dataset_path(d))},
                     {"davn:content_hash", d.content_hash},
                     {"davn:model_version", d.model_version},
                     {"davn:trajectory_source", d.trajectory_source}};
        const auto act = "bag:activity/replay/" + d.name;
        activity[act] = {{"prov:type", "davn:replay"},
                         {"davn:command", fmt::format("davn replay {} --config {} -o {}", trace_path(r.trace(d.trace)),
                                                      config_path(d), dataset_path(d))}};
        relation(generated, {{"prov:entity", e}, {"prov:activity", act}});
        relation(used, {{"prov:activity", act}, {"prov:entity", t}});
        relation(used, {{"prov:activity", act}, {"prov:entity", c}});
        relation(associated, {{"prov:activity", act}, {"prov:agent", davn_agent(d.davn_version, d.davn_commit)}});
        relation(derived, {{"prov:generatedEntity", e}, {"prov:usedEntity", t}});
    }
    const json doc = {{"prefix",
                       {{"davn", "urn:davn:"},
                        {"bag", fmt::format("urn:davn:release:{}-{}:", r.name, r.version)}}},
                      {"entity", entity},
                      {"activity", activity},
                      {"agent", agent},
                      {"wasGeneratedBy", generated},
                      {"used", used},
                      {"wasAssociatedWith", associated},
                      {"wasDerivedFrom", derived}};
    return doc.dump(2) + "\n";
}

std::vector<std::pair<std::string, std::string>> tag_files(const ReleaseRecord& r, const fs::path& bag) {
    return {{"README.md", datasheet(r, bag)},
            {"CITATION.cff", citation_cff(r)},
            {"datacite.json", datacite_json(r)},
            {"provenance.json", provenance_json(r, bag)},
            {"croissant.json", croissant_json(r, bag)}};
}

BagInfo bag_info(const ReleaseRecord& r) {
    return {{"Source-Organization", r.creators.front()},
            {"External-Identifier", fmt::format("{}-{}", r.name, r.version)},
            {"External-Description", fmt::format("davn release {} {}: {} datasets of UAV observations over {} recorded "
                                                 "traffic traces (SUMO)",
                                                 r.name, r.version, r.datasets.size(), r.traces.size())},
            {"Bagging-Date", r.date},
            {"Bag-Software-Agent", fmt::format("davn {} ({})", r.davn_version, r.davn_commit)}};
}

} // namespace davn::release
