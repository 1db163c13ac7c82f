// SPDX-License-Identifier: MIT
#include "formats/hash.hpp"

#include "common/error.hpp"
#include "common/sha256.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

namespace davn::formats::h5 {

namespace {

std::string shape_text(const std::vector<std::uint64_t>& dims) {
    if (dims.empty()) {
        return "scalar";
    }
    return fmt::format("{}", fmt::join(dims, "x"));
}

// Hashes the attributes of `obj` for which `wanted(name)` holds.
template <class Wanted> void hash_attributes_if(Sha256& h, const Object& obj, const std::string& path, Wanted wanted) {
    for (const auto& name : obj.attr_names()) {
        if (!wanted(name)) {
            continue;
        }
        const auto v = obj.attr(name);
        Sha256 vh;
        if (v.type == Type::string) {
            for (const auto& s : v.strings) {
                vh.update(s);
                vh.update(std::string_view("\0", 1));
            }
        } else if (v.type == Type::float64 || v.type == Type::float32) {
            vh.update(std::as_bytes(std::span(v.numbers)));
        } else {
            vh.update(std::as_bytes(std::span(v.integers)));
        }
        h.update(fmt::format("attribute {} {} {} {} {}\n", path, name, type_name(v.type), shape_text(v.dims),
                             vh.hex_digest()));
    }
}

void hash_attributes(Sha256& h, const Object& obj, const std::string& path, std::span<const std::string> excluded) {
    hash_attributes_if(h, obj, path, [&](const std::string& name) {
        // Bookkeeping, not content: dimension scales' references, and a
        // dataset's stored digest of its own values.
        return name != "DIMENSION_LIST" && name != "REFERENCE_LIST" && name != digest_attribute &&
               std::find(excluded.begin(), excluded.end(), name) == excluded.end();
    });
}

} // namespace

std::string content_hash(const File& file, std::span<const std::string> excluded_root_attributes) {
    return content_hash(file, excluded_root_attributes, {});
}

std::string content_hash(const File& file, std::span<const std::string> excluded_root_attributes,
                         const std::map<std::string, std::string>& known_data) {
    Sha256 h;
    h.update("group /\n");
    hash_attributes(h, file.root(), "/", excluded_root_attributes);
    visit(
        file.root(),
        [&](const std::string& p, const Group& g) {
            h.update(fmt::format("group {}\n", p));
            hash_attributes(h, g, p, {});
        },
        [&](const std::string& p, const Dataset& ds) {
            std::string digest;
            if (const auto it = known_data.find(p); it != known_data.end()) {
                digest = it->second;
            } else {
                const auto bytes = ds.read_bytes();
                Sha256 dh;
                dh.update(std::span(bytes));
                digest = dh.hex_digest();
            }
            h.update(fmt::format("dataset {} {} {} {}\n", p, type_name(ds.type()), shape_text(ds.dims()), digest));
            hash_attributes(h, ds, p, {});
        });
    return h.hex_digest();
}

std::string attributes_hash(const File& file, std::span<const std::string> names) {
    Sha256 h;
    hash_attributes_if(h, file.root(), "/", [&](const std::string& name) {
        return std::find(names.begin(), names.end(), name) != names.end();
    });
    return h.hex_digest();
}

} // namespace davn::formats::h5

namespace davn::formats {

namespace {

std::map<std::string, std::string> stored_digests(const h5::File& file) {
    std::map<std::string, std::string> known;
    h5::visit(
        file.root(), [](const std::string&, const h5::Group&) {},
        [&](const std::string& p, const h5::Dataset& ds) {
            if (ds.has_attr(h5::digest_attribute)) {
                known[p] = ds.attr_string(h5::digest_attribute);
            }
        });
    return known;
}

} // namespace

std::string canonical_hash(const h5::File& file) {
    const auto* l = declared_layout(file);
    // An unknown layout: every attribute is hashed.
    return h5::content_hash(file, l ? l->provenance_attributes : std::vector<std::string>{});
}

std::string canonical_hash(const std::filesystem::path& path) { return canonical_hash(h5::File::open(path)); }

std::string provenance_hash(const h5::File& file, const Layout& l) {
    std::vector<std::string> names;
    for (const auto& n : l.provenance_attributes) {
        if (n != content_hash_attribute && n != provenance_hash_attribute) names.push_back(n);
    }
    return h5::attributes_hash(file, names);
}

std::string store_hashes(h5::File& file, const Layout& l, const std::map<std::string, std::string>& known) {
    auto& root = file.root();
    root.set_attr(provenance_hash_attribute, provenance_hash(file, l));
    const auto hash = h5::content_hash(file, l.provenance_attributes, known);
    root.set_attr(content_hash_attribute, hash);
    return hash;
}

void verify_hashes(const h5::File& file) {
    const auto* l = declared_layout(file);
    if (l == nullptr) {
        throw Error(fmt::format("cannot read '{}': it declares no layout davn knows", file.path().string()));
    }
    const auto& root = file.root();
    const auto stored = root.attr_string(content_hash_attribute);
    const auto computed = h5::content_hash(file, l->provenance_attributes, stored_digests(file));
    if (computed != stored) {
        throw Error(fmt::format("cannot read '{}': its content does not match its content hash (stored {}, found "
                                "{}): the file was damaged or changed after it was written",
                                file.path().string(), short_digest(stored), short_digest(computed)));
    }
    const auto stored_prov = root.attr_string(provenance_hash_attribute);
    const auto prov = provenance_hash(file, *l);
    if (prov != stored_prov) {
        throw Error(fmt::format("cannot read '{}': its provenance attributes do not match their digest (stored {}, "
                                "found {}): the file was damaged or changed after it was written",
                                file.path().string(), short_digest(stored_prov), short_digest(prov)));
    }
}

} // namespace davn::formats
