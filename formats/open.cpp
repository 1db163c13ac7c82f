// SPDX-License-Identifier: MIT
// Opening a file as a layout: what a file is, and what to do with one of
// another kind.
#include "formats/layout.hpp"

#include "common/error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <fstream>

namespace davn::formats {

namespace {

// What a file that is not of the wanted layout looks like, for the message.
std::string what_it_is(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    char head[512] = {};
    in.read(head, sizeof head);
    const std::string_view text(head, static_cast<std::size_t>(in.gcount()));
    if (text.size() >= 2 && static_cast<unsigned char>(text[0]) == 0x1f && static_cast<unsigned char>(text[1]) == 0x8b) {
        return "gzip";
    }
    if (text.find("<fcd-export") != std::string_view::npos) {
        return "fcd";
    }
    if (text.find("<?xml") != std::string_view::npos || text.find('<') == 0) {
        return "xml";
    }
    return "other";
}

} // namespace

h5::File open_layout(const std::filesystem::path& path, std::string_view version) {
    return open_layout(path, std::span<const std::string_view>(&version, 1));
}

h5::File open_layout(const std::filesystem::path& path, std::span<const std::string_view> versions) {
    const auto name = path.string();
    const auto version = versions.front();
    const auto kind = std::string_view(version).substr(0, version.find("-v"));  // "trace", "dataset"
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        throw Error(fmt::format("cannot open '{}': no such file", name));
    }
    if (!h5::is_hdf5(path)) {
        const auto what = what_it_is(path);
        if (kind == "trace" && (what == "fcd" || what == "gzip")) {
            throw Error(fmt::format("'{}' is not a trace but {}: make a trace of it first with "
                                    "'davn ingest {} -o TRACE.h5'",
                                    name, what == "fcd" ? "SUMO FCD XML" : "gzip data (compressed FCD?)", name));
        }
        throw Error(fmt::format("cannot read '{}' as a {}: it is not an HDF5 file{}", name, kind,
                                what == "xml" ? " but XML" : ""));
    }
    auto file = h5::File::open(path);
    const auto& root = file.root();
    std::string declared;
    if (root.has_attr("schema_version")) {
        root.read_attr("schema_version", declared);
    }
    if (std::find(versions.begin(), versions.end(), declared) != versions.end()) {
        return file;
    }
    if (declared.empty()) {
        throw Error(fmt::format("cannot read '{}' as a {}: it is HDF5 but declares no davn layout", name, kind));
    }
    if (declared.starts_with("dataset-") && kind == "trace") {
        throw Error(fmt::format("'{}' is a dataset ({}), not a trace: replay takes a trace made by 'davn ingest'",
                                name, declared));
    }
    if (declared.starts_with("trace-") && kind == "dataset") {
        throw Error(fmt::format("'{}' is a trace ({}), not a dataset: make a dataset of it with 'davn replay'", name,
                                declared));
    }
    throw Error(fmt::format("cannot read '{}' as a {}: its layout is {}, this build reads {}", name, kind, declared,
                            fmt::join(versions, ", ")));
}

} // namespace davn::formats
