// SPDX-License-Identifier: MIT
#pragma once

// The canonical content hash: what a file holds, equal for equal content
// whatever its chunking, filters or the build that wrote it. Writers store
// it, readers prove a file against it, the validator recomputes it.
// Built on the HDF5 layer's public API (formats/h5.hpp).

#include "formats/h5.hpp"
#include "formats/layout.hpp"

#include <filesystem>
#include <map>
#include <span>
#include <string>

namespace davn::formats::h5 {

// The attribute in which writers store the sha256 of a dataset's values
// (of Dataset::read_bytes()): readers check a column against it, and the
// content hash can be proved without reading the data again. It derives
// from the values, so the content hash leaves it out.
inline constexpr const char* digest_attribute = "sha256";

// Canonical content hash of any HDF5 file. One text line per object, depth
// first in name order, with attributes after their object in name order:
//   "group <path>\n"
//   "dataset <path> <type> <d0>x<d1>... <sha256 of read_bytes()>\n"
//   "attribute <path> <name> <type> <d0>x...|scalar <sha256 of value bytes>\n"
// where value bytes are, per element, int64 or float64 little-endian for
// numbers and the UTF-8 text plus NUL for strings. The hash is the SHA-256 of
// all lines. Root attributes named in `excluded_root_attributes` and the
// dimension-scale bookkeeping attributes (DIMENSION_LIST, REFERENCE_LIST)
// are left out, and so is a dataset's attribute "sha256" (a digest of its
// own values that writers store). Equal for equal content whatever the
// chunking or filters.
std::string content_hash(const File& file, std::span<const std::string> excluded_root_attributes);

// The same hash, taking the sha256 of read_bytes() from `known_data` (path ->
// hex digest) for the datasets it names instead of reading them: for a
// writer that hashed its columns while appending them.
std::string content_hash(const File& file, std::span<const std::string> excluded_root_attributes,
                         const std::map<std::string, std::string>& known_data);

// The SHA-256 of the attribute lines (as in content_hash) of the root
// attributes named in `names` that the file has, in name order: a digest
// of what content_hash leaves out, so that a change to those is seen too.
std::string attributes_hash(const File& file, std::span<const std::string> names);

} // namespace davn::formats::h5

namespace davn::formats {

// The two root attributes every layout's writer stores last: the canonical
// content hash (what the file holds: equal for equal data whatever made it)
// and the digest of the provenance attributes it leaves out. Together they
// cover every attribute.
// The definition of the content hash files store; sweeps key their ingest
// jobs with it, so files of an older definition are made again. 2: the
// provenance attributes are left out.
inline constexpr int content_hash_version = 2;
inline constexpr const char* content_hash_attribute = "content_hash";
inline constexpr const char* provenance_hash_attribute = "provenance_sha256";

// The canonical content hash of a file of any layout: every group, dataset
// and attribute except the layout's provenance attributes (h5::content_hash).
std::string canonical_hash(const h5::File& file);
std::string canonical_hash(const std::filesystem::path& path);

// What provenance_sha256 holds for a file of `layout`: the attributes hash
// of its provenance attributes but the two digests themselves.
std::string provenance_hash(const h5::File& file, const Layout& layout);

// Computes and stores both, taking the digests of the datasets in `known`
// (path -> sha256 of their values) instead of reading them; returns the
// content hash.
std::string store_hashes(h5::File& file, const Layout& layout, const std::map<std::string, std::string>& known);

// Proves a file's content cheaply: its attributes and the datasets without
// a stored digest, read and hashed, with the stored digests of the others,
// must give the stored content hash, and the provenance attributes their
// stored digest. davn::Error naming the file when they do not. The stored
// digests are proved when their data is read (Fletcher32, or a reader's own
// check) or by validate.
void verify_hashes(const h5::File& file);

} // namespace davn::formats
