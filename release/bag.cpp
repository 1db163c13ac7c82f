// SPDX-License-Identifier: MIT
#include "release/bag.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/sha256.hpp"
#include "common/text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

namespace davn::release {

namespace fs = std::filesystem;

namespace {

constexpr const char* manifest_name = "manifest-sha256.txt";
constexpr const char* tagmanifest_name = "tagmanifest-sha256.txt";

// RFC 8493 2.1.3: CR, LF and % in a path are percent-encoded.
std::string encode_path(const std::string& p) {
    std::string out;
    for (const char c : p) {
        if (c == '%') out += "%25";
        else if (c == '\r') out += "%0D";
        else if (c == '\n') out += "%0A";
        else out += c;
    }
    return out;
}

std::string decode_path(const std::string& p) {
    std::string out;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p[i] == '%' && i + 2 < p.size()) {
            const auto code = p.substr(i + 1, 2);
            if (code == "25") { out += '%'; i += 2; continue; }
            if (code == "0D" || code == "0d") { out += '\r'; i += 2; continue; }
            if (code == "0A" || code == "0a") { out += '\n'; i += 2; continue; }
        }
        out += p[i];
    }
    return out;
}

// Two spaces between digest and path: what sha256sum writes and reads.
std::string manifest_text(const fs::path& dir, const std::vector<std::string>& paths) {
    std::string out;
    for (const auto& p : paths) out += fmt::format("{}  {}\n", sha256_file(dir / p), encode_path(p));
    return out;
}

struct Manifest {
    std::map<std::string, std::string> digests;  // path -> sha256
    std::vector<std::string> problems;
};

Manifest read_manifest(const fs::path& dir, const char* name) {
    Manifest m;
    const auto text = read_file(dir / name);
    std::size_t line = 0;
    for (auto l : split_lines(text)) {
        ++line;
        if (!l.empty() && l.back() == '\r') l.pop_back();  // CRLF, which RFC 8493 allows
        if (l.empty()) continue;
        const auto space = l.find_first_of(" \t");
        const auto path_at = space == std::string::npos ? space : l.find_first_not_of(" \t*", space);
        const auto digest = l.substr(0, space);
        if (path_at == std::string::npos || digest.size() != 64 ||
            digest.find_first_not_of("0123456789abcdef") != std::string::npos) {
            m.problems.push_back(fmt::format("{}:{}: not a line 'SHA256  PATH': '{}'", name, line, l));
            continue;
        }
        m.digests[decode_path(l.substr(path_at))] = digest;
    }
    return m;
}

// Payload-Oxum: total bytes of the payload, "." the number of files.
std::string payload_oxum(const fs::path& dir, const std::vector<std::string>& payload) {
    std::uintmax_t bytes = 0;
    for (const auto& p : payload) bytes += fs::file_size(dir / p);
    return fmt::format("{}.{}", bytes, payload.size());
}

bool is_payload(const std::string& p) { return p.starts_with("data/"); }

} // namespace

std::vector<std::string> files_below(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        // A symbolic link is not followed: it is no file of the folder.
        if (e.is_regular_file() && !e.is_symlink()) out.push_back(e.path().lexically_relative(dir).generic_string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::string> odd_entries_below(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        if (e.is_symlink() || (!e.is_regular_file() && !e.is_directory())) {
            out.push_back(e.path().lexically_relative(dir).generic_string());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

void finish_bag(const fs::path& dir, const BagInfo& info, const std::function<TagFiles()>& make_tags) {
    write_file(dir / "bagit.txt", "BagIt-Version: 1.0\nTag-File-Character-Encoding: UTF-8\n");
    std::vector<std::string> payload, tags;
    for (const auto& p : files_below(dir)) {
        if (is_payload(p)) payload.push_back(p);
    }
    write_file(dir / manifest_name, manifest_text(dir, payload));
    for (const auto& [name, text] : make_tags()) write_file(dir / name, text);
    for (const auto& p : files_below(dir)) {
        if (p == manifest_name || p == tagmanifest_name || p == "bag-info.txt" || is_payload(p)) continue;
        tags.push_back(p);
    }
    std::string text;
    for (const auto& [k, v] : info) text += fmt::format("{}: {}\n", k, v);
    text += fmt::format("Payload-Oxum: {}\n", payload_oxum(dir, payload));
    write_file(dir / "bag-info.txt", text);
    tags.push_back("bag-info.txt");
    tags.push_back(manifest_name);
    std::sort(tags.begin(), tags.end());
    write_file(dir / tagmanifest_name, manifest_text(dir, tags));
}

std::map<std::string, std::string> payload_digests(const fs::path& dir) {
    auto m = read_manifest(dir, manifest_name);
    if (!m.problems.empty()) throw Error(fmt::format("cannot read {}: {}", (dir / manifest_name).string(), m.problems.front()));
    return std::move(m.digests);
}

BagInfo read_bag_info(const fs::path& dir) {
    BagInfo out;
    std::error_code ec;
    if (!fs::exists(dir / "bag-info.txt", ec)) return out;
    for (auto l : split_lines(read_file(dir / "bag-info.txt"))) {
        if (!l.empty() && l.back() == '\r') l.pop_back();
        // A line that begins with white space continues the value before it.
        if (!l.empty() && (l[0] == ' ' || l[0] == '\t') && !out.empty()) {
            out.back().second.append(" ").append(trim(l));
            continue;
        }
        const auto colon = l.find(':');
        if (colon == std::string::npos) continue;
        out.emplace_back(trim(l.substr(0, colon)), trim(l.substr(colon + 1)));
    }
    return out;
}

bool BagCheck::ok() const {
    return problems.empty() && std::all_of(files.begin(), files.end(), [](const FileCheck& f) { return f.status == "ok"; });
}

BagCheck check_bag(const fs::path& dir) {
    BagCheck r;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
        throw Error(fmt::format("cannot verify '{}': no such folder", dir.string()));
    }
    if (!fs::exists(dir / "bagit.txt", ec)) {
        throw Error(fmt::format("cannot verify '{}': it has no bagit.txt, so it is no BagIt bag", dir.string()));
    }
    if (read_file(dir / "bagit.txt").find("BagIt-Version: 1.0") == std::string::npos) {
        r.problems.push_back("bagit.txt does not declare BagIt-Version: 1.0");
    }
    for (const char* name : {manifest_name, tagmanifest_name}) {
        if (!fs::exists(dir / name, ec)) {
            r.problems.push_back(fmt::format("{} is missing", name));
        }
    }
    if (!r.problems.empty()) return r;
    const auto payload_manifest = read_manifest(dir, manifest_name);
    const auto tag_manifest = read_manifest(dir, tagmanifest_name);
    r.problems.insert(r.problems.end(), payload_manifest.problems.begin(), payload_manifest.problems.end());
    r.problems.insert(r.problems.end(), tag_manifest.problems.begin(), tag_manifest.problems.end());

    const auto present = files_below(dir);
    const std::set<std::string> present_set(present.begin(), present.end());
    std::map<std::string, FileCheck> checks;
    auto check_entries = [&](const Manifest& m, const char* name, bool payload) {
        for (const auto& [path, digest] : m.digests) {
            if (payload != is_payload(path)) {
                r.problems.push_back(fmt::format("{} lists '{}', which is {} file", name, path,
                                                 payload ? "no payload" : "a payload"));
                continue;
            }
            if (!present_set.contains(path)) {
                checks[path] = {"MISSING", path, fmt::format("listed in {}", name), ""};
            } else if (const auto found = sha256_file(dir / path); found != digest) {
                checks[path] = {"MISMATCH", path,
                                fmt::format("sha256 {} where {} says {}", short_digest(found), name, short_digest(digest)),
                                found};
            } else {
                checks[path] = {"ok", path, "", found};
            }
        }
    };
    check_entries(payload_manifest, manifest_name, true);
    check_entries(tag_manifest, tagmanifest_name, false);
    std::vector<std::string> payload;
    for (const auto& p : present) {
        if (is_payload(p)) payload.push_back(p);
        if (checks.contains(p) || p == tagmanifest_name) continue;
        checks[p] = {"EXTRA", p, fmt::format("in no manifest ({})", is_payload(p) ? manifest_name : tagmanifest_name), ""};
    }
    for (const auto& p : odd_entries_below(dir)) {
        checks[p] = {"EXTRA", p, "not a regular file (a bag holds files and folders only)", ""};
    }
    for (auto& [p, c] : checks) r.files.push_back(std::move(c));

    std::string declared;
    for (const auto& [k, v] : read_bag_info(dir)) {
        if (k == "Payload-Oxum") declared = v;
    }
    const auto found = payload_oxum(dir, payload);
    if (declared.empty()) {
        r.problems.push_back("bag-info.txt has no Payload-Oxum");
    } else if (declared != found) {
        r.problems.push_back(fmt::format("Payload-Oxum is {}, the payload has {} (bytes.files)", declared, found));
    }
    return r;
}

} // namespace davn::release
