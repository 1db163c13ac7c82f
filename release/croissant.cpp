// SPDX-License-Identifier: MIT
#include "release/croissant.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/text.hpp"
#include "formats/dataset.hpp"
#include "formats/layout.hpp"
#include "pipeline/score_fields.hpp"
#include "release/bag.hpp"
#include "release/metadata.hpp"
#include "traffic/parameters.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <type_traits>

namespace davn::release {

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace detail;

namespace {

constexpr const char* croissant_version = "http://mlcommons.org/croissant/1.0";
constexpr const char* index_file = "data/sweep/index.json";
constexpr const char* record_file = "data/release.json";

// Croissant 1.0's JSON-LD context (its specification's appendix 1), inline.
json context() {
    json c = {{"@language", "en"},
              {"@vocab", "https://schema.org/"},
              {"sc", "https://schema.org/"},
              {"cr", "http://mlcommons.org/croissant/"},
              {"rai", "http://mlcommons.org/croissant/RAI/"},
              {"dct", "http://purl.org/dc/terms/"},
              {"conformsTo", "dct:conformsTo"},
              {"data", {{"@id", "cr:data"}, {"@type", "@json"}}},
              {"dataType", {{"@id", "cr:dataType"}, {"@type", "@vocab"}}},
              {"examples", {{"@id", "cr:examples"}, {"@type", "@json"}}}};
    for (const char* term : {"citeAs", "column", "extract", "field", "fileObject", "fileProperty", "fileSet", "format",
                             "includes", "isLiveDataset", "jsonPath", "key", "md5", "parentField", "path", "recordSet",
                             "references", "regex", "repeated", "replace", "separator", "source", "subField",
                             "transform"}) {
        c[term] = fmt::format("cr:{}", term);
    }
    return c;
}

// A payload file's media type, by its last extension.
std::string media_type(const std::string& path) {
    static const std::map<std::string, std::string> types = {
        {".h5", "application/x-hdf5"}, {".json", "application/json"}, {".toml", "application/toml"},
        {".xml", "application/xml"},   {".sumocfg", "application/xml"}, {".gz", "application/gzip"},
        {".log", "text/plain"},        {".txt", "text/plain"},         {".csv", "text/csv"},
        {".md", "text/markdown"},      {".py", "text/x-python"},       {".sh", "application/x-sh"},
        {".osm", "application/vnd.openstreetmap.data+xml"},
    };
    const auto it = types.find(fs::path(path).extension().string());
    return it == types.end() ? "application/octet-stream" : it->second;
}

json person_or_organisation(const std::string& s) {
    const auto c = creator(s);
    if (!c.person()) return {{"@type", "sc:Organization"}, {"name", c.name}};
    return {{"@type", "sc:Person"}, {"name", c.given + " " + c.family}, {"givenName", c.given},
            {"familyName", c.family}};
}

// Every payload file, in the manifest's order, with the manifest's sha256.
json distribution(const ReleaseRecord& r, const fs::path& bag) {
    const auto entries = bag_contents(r);
    json files = json::array();
    for (const auto& [path, sha256] : payload_digests(bag)) {
        if (!path.starts_with("data/")) continue;  // the bag check names it
        json f = {{"@type", "cr:FileObject"},
                  {"@id", path},
                  {"name", path},
                  {"contentUrl", path},
                  {"contentSize", fmt::format("{} B", fs::file_size(bag / path))},
                  {"encodingFormat", media_type(path)},
                  {"sha256", sha256}};
        for (const auto& e : entries) {
            if (!e.prefix.empty() && path.starts_with(e.prefix)) {
                f["description"] = e.what;
                break;
            }
        }
        files.push_back(std::move(f));
    }
    return files;
}

// "MEANING, in UNIT"; a share or count ("1") is said without one.
std::string with_unit(const std::string& meaning, std::string_view unit) {
    return unit.empty() || unit == "1" ? meaning : fmt::format("{}, in {}", meaning, unit);
}

// A field of record set `set` whose values `json_path` selects in `file`
// (none: no source).
json field(const std::string& set, const std::string& name, const std::string& description, std::string_view unit,
           const char* data_type, const std::string& file, const std::string& json_path) {
    json f = {{"@type", "cr:Field"}, {"@id", set + "/" + name}, {"name", name}, {"description", description}};
    if (!unit.empty()) f["unitText"] = unit;  // schema.org's: Croissant 1.0 has no unit of its own
    if (data_type) f["dataType"] = data_type;
    if (!file.empty()) f["source"] = {{"fileObject", {{"@id", file}}}, {"extract", {{"jsonPath", json_path}}}};
    return f;
}

template <class T> const char* data_type_of() {
    if constexpr (std::is_floating_point_v<T>) return "sc:Float";
    else if constexpr (std::is_integral_v<T>) return "sc:Integer";
    else return "sc:Text";
}

// The scores of data/release.json, one record per dataset, a field per key
// of pipeline::score_fields().
json scores_record_set(const ReleaseRecord& r) {
    const std::string set = "scores", at = "$.datasets[*].score";
    json fields = json::array();
    for (const auto& s : pipeline::score_fields()) {
        const std::string key(s.key), meaning(s.meaning);
        const char* type = nullptr;
        switch (s.kind) {
        case pipeline::ScoreKind::text: type = "sc:Text"; break;
        case pipeline::ScoreKind::number: type = "sc:Float"; break;
        case pipeline::ScoreKind::object: type = "sc:Text"; break;  // a JSON object of named values
        case pipeline::ScoreKind::integer:
        case pipeline::ScoreKind::integers: type = "sc:Integer"; break;
        case pipeline::ScoreKind::parameters: break;
        }
        if (type) {
            auto f = field(set, key, with_unit(meaning, s.unit), s.unit, type, record_file, at + "." + key);
            if (s.kind == pipeline::ScoreKind::integers) f["repeated"] = true;
            fields.push_back(std::move(f));
            continue;
        }
        // The parameters the scores give (those of their runs' demand kinds).
        json sub = json::array();
        traffic::for_each_parameter(
            [&]<class T>(const traffic::ParameterInfo& p, const T&) {
                const std::string name(p.json_key), help(p.help);
                const bool given = std::any_of(r.datasets.begin(), r.datasets.end(), [&](const DatasetRecord& d) {
                    const auto t = d.score.find(key);
                    return t != d.score.end() && t->is_object() && t->contains(name);
                });
                if (!given) return;
                // A duration is typed in seconds and kept in milliseconds.
                const auto description = std::is_same_v<T, std::int64_t> ? help + "; stored in ms"
                                                                          : with_unit(help, p.unit);
                sub.push_back(field(set + "/" + key, name, description, p.unit, data_type_of<T>(), record_file,
                                    fmt::format("{}.{}.{}", at, key, name)));
            },
            traffic::Parameters{});
        if (sub.empty()) continue;  // null in every row
        auto f = field(set, key, meaning + " (null for a trace of no run)", "", nullptr, "", "");
        f["subField"] = std::move(sub);
        fields.push_back(std::move(f));
    }
    return {{"@type", "cr:RecordSet"},
            {"@id", set},
            {"name", set},
            {"description", "What each dataset's placement achieved over its trace (davn score), one record per "
                            "dataset, as data/release.json records it."},
            {"key", {{"@id", set + "/dataset"}}},
            {"field", std::move(fields)}};
}

// The keys of an entry of a sweep's index.json (pipeline::write_index).
struct IndexKey {
    const char* key;
    const char* data_type;  // nullptr: the parameters, a field each
    const char* meaning;
};
constexpr IndexKey index_keys[] = {
    {"dataset", "sc:Text", "the dataset's path in the sweep's folder (data/release.json names it in this bag by its key)"},
    {"key", "sc:Text", "the dataset's job key in the sweep, as data/release.json gives it"},
    {"config", "sc:Text", "the path of its effective replay config in the sweep's folder"},
    {"trace", "sc:Text", "the path of the trace it was replayed from in the sweep's folder"},
    {"run", "sc:Text", "the folder of the SUMO run the trace was ingested from, in the sweep's folder"},
    {"parameters", nullptr, "the dataset's parameters in the sweep: its run's traffic parameters, its replay seed "
                            "and its values of the replay grid"},
    {"split", "sc:Text", "the split (train, val, test) of its traffic seed, null for a seed the split leaves out"},
};

// One parameter of the index, by its index key, with the values it takes.
json index_parameter(const std::string& set, const std::string& key, const std::vector<const json*>& values) {
    std::string meaning = fmt::format("the replay config's `{}`, one value of the sweep's [replay.grid] (davn "
                                      "docs/MODEL.md)", key);
    std::string unit;
    if (key == "seed") meaning = "the replay's seed (D7), one of the sweep's [replay] seeds";
    traffic::for_each_parameter(
        [&]<class T>(const traffic::ParameterInfo& p, const T&) {
            if (p.index_key != key) return;
            meaning = p.help;
            unit = std::is_same_v<T, std::int64_t> ? "s" : std::string(p.unit);  // durations in seconds, as value_text
        },
        traffic::Parameters{});
    // The JSON type of its values: a float among integers makes it Float.
    std::set<std::string> types;
    bool repeated = false;
    for (const auto* v : values) {
        const auto* x = v;
        if (v->is_array()) {
            repeated = true;
            if (v->empty()) continue;
            x = &v->front();
        }
        types.insert(x->is_number_integer() ? "sc:Integer"
                     : x->is_number()       ? "sc:Float"
                     : x->is_boolean()      ? "sc:Boolean"
                                            : "sc:Text");
    }
    const char* type = types.size() == 1                                                     ? types.begin()->c_str()
                       : types == std::set<std::string>{"sc:Float", "sc:Integer"} ? "sc:Float"
                                                                                             : "sc:Text";
    auto f = field(set, key, with_unit(meaning, unit), unit, type, index_file,
                   fmt::format("$.datasets[*].parameters['{}']", key));
    if (repeated) f["repeated"] = true;
    return f;
}

// The sweep's index.json, one record per dataset the sweep made.
json index_record_set(const fs::path& bag) {
    const std::string set = "index";
    json index;
    std::set<std::string> present;
    std::map<std::string, std::vector<const json*>> parameters;
    try {
        index = json::parse(read_file(bag / index_file));
        for (const auto& d : index.at("datasets")) {
            for (const auto& [k, v] : d.items()) present.insert(k);
            if (d.contains("parameters")) {
                for (const auto& [k, v] : d.at("parameters").items()) parameters[k].push_back(&v);
            }
        }
    } catch (const json::exception& e) {
        throw Error(fmt::format("cannot read {}: {}", (bag / index_file).string(), lower_first(e.what())));
    }
    for (const auto& k : present) {
        if (std::none_of(std::begin(index_keys), std::end(index_keys), [&](const IndexKey& i) { return k == i.key; })) {
            throw Error(fmt::format("cannot describe {}: its key '{}' is none croissant.json knows", index_file, k));
        }
    }
    json fields = json::array();
    for (const auto& i : index_keys) {
        if (!present.contains(i.key)) continue;
        if (i.data_type) {
            fields.push_back(field(set, i.key, i.meaning, "", i.data_type, index_file,
                                   fmt::format("$.datasets[*].{}", i.key)));
            continue;
        }
        auto f = field(set, i.key, i.meaning, "", nullptr, "", "");
        f["subField"] = json::array();
        for (const auto& [k, values] : parameters) f["subField"].push_back(index_parameter(set + "/" + i.key, k, values));
        fields.push_back(std::move(f));
    }
    return {{"@type", "cr:RecordSet"},
            {"@id", set},
            {"name", set},
            {"description", "The sweep's index of the datasets it made, as davn sweep wrote it: paths in the sweep's "
                            "folder, keys and parameters."},
            {"key", {{"@id", set + "/key"}}},
            {"field", std::move(fields)}};
}

// /observations' features (its last axis, /feature), given inline.
json features_record_set() {
    const std::string set = "features";
    const auto& obs = formats::layout(formats::dataset_layout).dataset("/observations");
    json data = json::array();
    const auto all = features();
    for (std::size_t f = 0; f < all.size(); ++f) {
        data.push_back({{set + "/index", f},
                        {set + "/name", all[f].name},
                        {set + "/unit", all[f].unit},
                        {set + "/description", all[f].meaning}});
    }
    return {{"@type", "cr:RecordSet"},
            {"@id", set},
            {"name", set},
            {"dataType", "sc:Enumeration"},
            {"description", fmt::format("The features of /observations [time, uav, feature] in every dataset (HDF5 "
                                        "layout {}), in the order of its last axis: the {}.",
                                        formats::dataset_layout, obs.long_name)},
            {"key", {{"@id", set + "/name"}}},
            {"field", json::array({field(set, "index", "the feature's index in /observations' last axis", "",
                                         "sc:Integer", "", ""),
                                   field(set, "name", "the feature's name, as in /feature", "", "sc:Text", "", ""),
                                   field(set, "unit", "the feature's unit (UDUNITS; 1: a count or a sign)", "",
                                         "sc:Text", "", ""),
                                   field(set, "description", "what the feature is, with the model's decisions it "
                                                             "follows (davn docs/MODEL.md)",
                                         "", "sc:Text", "", "")})},
            {"data", std::move(data)}};
}

// The Responsible-AI fields, from the record: how the data came about and
// what it can and cannot be used for.
void responsible_ai(const ReleaseRecord& r, const fs::path& bag, json& d) {
    std::set<std::string> sumo, scenarios, builds;
    for (const auto& run : r.runs) {
        sumo.insert(run.inputs.sumo_version);
        scenarios.insert(run.inputs.scenario_name);
    }
    for (const auto& ds : r.datasets) builds.insert(fmt::format("davn {} ({}), model version {}", ds.davn_version,
                                                                ds.davn_commit, ds.model_version));
    std::string names;
    for (const auto& s : scenarios) names += fmt::format("{}'{}'", names.empty() ? "" : ", ", s);
    const auto traffic = r.runs.empty()
        ? std::string("SUMO simulated the traffic of the traces, in runs this bag does not hold")
        : fmt::format("{} simulated the traffic of {} run{} of davn's scenario{} {}, with the parameters "
                      "data/release.json records for each, and wrote every vehicle's state at every step",
                      fmt::join(sumo, ", "), r.runs.size(), r.runs.size() == 1 ? "" : "s",
                      scenarios.size() == 1 ? "" : "s", names);
    d["rai:hasSyntheticData"] = true;
    d["rai:dataCollectionType"] = "Others: computer simulation (SUMO's traffic, davn's UAV model); nothing was measured";
    d["rai:dataCollection"] = fmt::format(
        "Simulated, not measured. {}; davn ingested each run into a trace and replayed UAV placements over the "
        "traces with the model of the technical report \"{}\", by {}: each dataset holds the observations of "
        "every UAV at every step of its trace. The runs, traces and configs are in this bag, and `davn verify "
        "--regenerate=scratch` makes every file again.",
        traffic, report_title, fmt::join(builds, "; "));
    d["rai:dataCollectionRawData"] =
        "SUMO's output for each run (floating car data and collisions, in data/runs/NAME/) with the scenario, "
        "network and routes that made it. The vehicles, their routes and their drivers' behaviour are simulated; "
        "the road network is the scenario's, stored with each run (davn's own scenarios are drawn by hand; a "
        "network converted from map data carries only the roads' geometry).";
    d["rai:dataCollectionMissingData"] =
        "No step is left out: each dataset holds every step of its trace. What cannot be computed is NaN in the "
        "datasets and null in the scores, never filled in: means over a UAV's served vehicles when it serves none "
        "(all but mean_energy), risky and blocking times without leader attributes.";
    d["rai:dataPreprocessingProtocol"] =
        "davn ingest turned each run's FCD into a trace of columns, davn replay each trace and config into a "
        "dataset; provenance.json gives the command that made each file. The traces are stored repacked with "
        "gzip, with the content hash they had.";
    d["rai:dataAnnotationProtocol"] =
        "None: no value was labelled by people; every value is computed from the simulation by davn's model.";
    d["rai:personalSensitiveInformation"] =
        "None: no person is observed or described. The vehicles and drivers are SUMO's simulated agents, known by "
        "SUMO's ids. The runs' manifests record the command line and program paths of the machine that ran SUMO "
        "(e.g. /usr/bin/sumo), and this metadata names the release's creators.";
    d["rai:dataBiases"] =
        "Nothing is sampled from real traffic: the vehicles, speeds, gaps and kinds of driver are what SUMO's "
        "car-following and lane-change models make of each scenario and of the run's parameters (among them the "
        "shares of aggressive and emergency vehicles, in data/release.json). The placements and what they achieve "
        "follow the report's model as davn reads it (docs/MODEL.md), with its simplifications: results on these "
        "scenarios and parameters need not hold on other roads or under other demand.";
    d["rai:dataLimitations"] = known_limits(r, bag);
    d["rai:dataUseCases"] = {
        "Training and evaluating models that place UAVs over road traffic, or that predict what a placement "
        "achieves (coverage, request delay, energy, risky and blocking time) from the UAVs' observations.",
        "Comparing placement policies and trajectories on the same traffic: the datasets of one trace differ only "
        "in their replay parameters (the scores record set).",
        "Regression tests and benchmarks of placement methods: each dataset is made again from its trace and "
        "config, to the same bytes by the same davn build.",
        "Not for conclusions about real traffic, radio channels or UAV energy without validation against "
        "measurements."};
    d["rai:dataSocialImpact"] =
        "Research data for drone-assisted vehicular networks, e.g. serving emergency vehicles on a highway. No "
        "person is described, so the data expose no one. Models trained on simulation alone may not transfer to "
        "real roads: UAVs flown over real traffic on their advice need validation with measurements, and the "
        "local rules for flying apply.";
    d["rai:dataReleaseMaintenancePlan"] =
        "A release is never changed: manifest-sha256.txt and tagmanifest-sha256.txt fix every file (sha256sum -c, "
        "or davn verify). A correction is a new release under a new version (MAJOR.MINOR.PATCH).";
}

} // namespace

std::string croissant_json(const ReleaseRecord& r, const fs::path& bag) {
    json creators = json::array();
    for (const auto& c : r.creators) creators.push_back(person_or_organisation(c));
    const auto license = license_uri(r.license);
    json record_sets = json::array({scores_record_set(r)});
    if (std::find(r.sweep_files.begin(), r.sweep_files.end(), index_file) != r.sweep_files.end()) {
        record_sets.push_back(index_record_set(bag));
    }
    record_sets.push_back(features_record_set());
    json d = {{"@context", context()},
              {"@type", "sc:Dataset"},
              {"conformsTo", croissant_version},
              {"name", r.name},
              {"alternateName", title(r)},
              {"description", abstract(r)},
              {"version", r.version},
              {"datePublished", r.date},
              {"license", license.empty() ? r.license : license},
              {"creator", creators},
              {"publisher", person_or_organisation(r.publisher)},
              {"keywords", std::vector<std::string>(std::begin(keywords), std::end(keywords))},
              {"inLanguage", "en"},
              {"isLiveDataset", false},
              {"citation",
               {fmt::format("{} {}, {}, technical report, {}, {}", report_author_given, report_author_family,
                            report_title, report_publisher, report_year),
                fmt::format("https://doi.org/{}", sumo_doi)}},
              {"distribution", distribution(r, bag)},
              {"recordSet", std::move(record_sets)}};
    responsible_ai(r, bag, d);
    return d.dump(2) + "\n";
}

} // namespace davn::release
