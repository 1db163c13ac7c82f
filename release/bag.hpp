// SPDX-License-Identifier: MIT
#pragma once

// BagIt bags (RFC 8493, version 1.0) with SHA-256 manifests: the payload
// under data/, tag files beside it. A bag's manifests are what `sha256sum
// -c` reads, so a reader can check it without davn.

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace davn::release {

// bag-info.txt fields in the order given; Payload-Oxum is added.
using BagInfo = std::vector<std::pair<std::string, std::string>>;

// Tag files by name, with their text.
using TagFiles = std::vector<std::pair<std::string, std::string>>;

// Completes the bag in `dir`, whose payload is under dir/data and whose
// other files are tag files: writes bagit.txt, manifest-sha256.txt (every
// payload file), then the tag files `tags` gives (made after the manifest,
// so they may read it), bag-info.txt (`info`, then Payload-Oxum) and
// tagmanifest-sha256.txt (every tag file but itself). Paths in sorted
// order, so the same files give the same bytes.
void finish_bag(const std::filesystem::path& dir, const BagInfo& info, const std::function<TagFiles()>& tags);

// manifest-sha256.txt's digest of each payload file, by its path ("data/...");
// davn::Error naming a line that is no 'SHA256  PATH'.
std::map<std::string, std::string> payload_digests(const std::filesystem::path& dir);

// One file's outcome: "ok", "MISMATCH", "MISSING" or "EXTRA", with why.
struct FileCheck {
    std::string status;
    std::string path;  // relative to the bag, "data/..." or a tag file
    std::string detail;
    std::string sha256;  // the file's digest, when it was read
};

struct BagCheck {
    std::vector<FileCheck> files;     // every manifest entry and every file found, in path order
    std::vector<std::string> problems;  // the bag's own declarations (bagit.txt, Payload-Oxum, manifest lines)
    bool ok() const;
};

// Checks a bag: its declaration, every payload and tag checksum, no file
// missing and none extra, Payload-Oxum.
BagCheck check_bag(const std::filesystem::path& dir);

// bag-info.txt's fields; empty when there is none.
BagInfo read_bag_info(const std::filesystem::path& dir);

// Every regular file below `dir`, as paths relative to it with '/', sorted;
// symbolic links are not followed.
std::vector<std::string> files_below(const std::filesystem::path& dir);

// What below `dir` is neither a regular file nor a folder: symbolic links,
// FIFOs, sockets, devices; relative paths, sorted.
std::vector<std::string> odd_entries_below(const std::filesystem::path& dir);

} // namespace davn::release
