// SPDX-License-Identifier: MIT
#include "cli/commands.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "release/release.hpp"

#include <fmt/format.h>

#include <memory>

namespace davn::cli {

namespace {

struct ReleaseArgs {
    std::vector<std::string> inputs, traces, runs, creators;
    std::string output, name, version, date, publisher, license = "CC-BY-4.0";
    bool no_fcd = false, archive = false, force = false;
};

} // namespace

void add_release(CLI::App& app) {
    auto a = std::make_shared<ReleaseArgs>();
    auto* sub = app.add_subcommand("release", "make an archival release: a BagIt bag of datasets with the traces, "
                                              "runs and configs that made them");
    sub->add_option("INPUT", a->inputs, "a sweep's index.json, or datasets (.h5) with --trace")->required();
    sub->add_option("-o,--output", a->output, "the bag's folder")->required();
    sub->add_option("--name", a->name, "release name, e.g. davn-report (letters, digits, '.', '-', '_')")->required();
    sub->add_option("--version", a->version, "release version, e.g. 1.0.0")->required();
    sub->add_option("--date", a->date, "release date YYYY-MM-DD (default: SOURCE_DATE_EPOCH; never the clock)");
    sub->add_option("--creator", a->creators, "a creator, 'Family, Given' or an organisation (repeatable; default davn)");
    sub->add_option("--publisher", a->publisher, "publisher for the citation metadata (default: the first creator)");
    sub->add_option("--license", a->license, "SPDX licence identifier of the data (default CC-BY-4.0)");
    sub->add_option("--trace", a->traces, "the trace of a dataset given directly (repeatable)");
    sub->add_option("--run", a->runs, "the run folder of such a trace (repeatable)");
    sub->add_flag("--no-fcd", a->no_fcd, "leave the runs' FCD (fcd.xml.gz) out");
    sub->add_flag("--archive", a->archive, "also write NAME-VERSION.tar.gz beside the bag, deterministically");
    sub->add_flag("--force", a->force, "replace an existing bag or archive");
    sub->footer("The bag holds data/datasets, configs, traces (compressed), runs, the sweep's files and\n"
                "data/release.json, with a datasheet (README.md), CITATION.cff, datacite.json and\n"
                "provenance.json. The same inputs give the same bytes. Check it with 'sha256sum -c\n"
                "manifest-sha256.txt' in the bag, or 'davn verify'.");
    sub->callback([a] {
        release::ReleaseOptions o;
        o.inputs.assign(a->inputs.begin(), a->inputs.end());
        o.traces.assign(a->traces.begin(), a->traces.end());
        o.runs.assign(a->runs.begin(), a->runs.end());
        o.output = a->output;
        o.name = a->name;
        o.version = a->version;
        if (!a->date.empty()) o.date = a->date;
        else if (const auto d = release::source_date()) o.date = *d;
        else throw UsageError("a release needs a date: give --date YYYY-MM-DD or set SOURCE_DATE_EPOCH");
        o.creators = a->creators;
        o.publisher = a->publisher;
        o.license = a->license;
        o.fcd = !a->no_fcd;
        o.archive = a->archive;
        o.force = a->force;
        const auto r = release::make_release(o);
        log("release: wrote {} ({} datasets, {} traces, {} runs; {} files, {:.1f} MB of payload)", r.bag.string(),
            r.record.datasets.size(), r.record.traces.size(), r.record.runs.size(), r.files,
            static_cast<double>(r.payload_bytes) / 1e6);
        fmt::print("{}\n", r.bag.string());
        if (r.archive) fmt::print("{}\n", r.archive->string());
    });
}

} // namespace davn::cli
