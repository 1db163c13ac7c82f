// SPDX-License-Identifier: MIT
#include "common/files.hpp"

#include "common/error.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <random>
#include <system_error>
#include <fcntl.h>
#include <unistd.h>

namespace davn {

namespace fs = std::filesystem;

namespace {

fs::path temp_sibling(const fs::path& target) {
    // The name only has to be unique among concurrent writers; it never
    // reaches an output, so a nondeterministic source is fine here.
    std::random_device rd;
    const auto tag = fmt::format(".{}.tmp-{}-{:08x}", target.filename().string(),
                                 static_cast<long>(::getpid()), rd());
    return target.parent_path() / tag;
}

} // namespace

AtomicOutput::AtomicOutput(fs::path target, bool force, Kind kind)
    : m_target(std::move(target)), m_kind(kind), m_force(force) {
    if (m_target.filename().empty()) {
        m_target = m_target.parent_path();
    }
    std::error_code ec;
    if (fs::exists(m_target, ec) && !m_force) {
        throw UsageError(fmt::format("'{}' exists; use --force to replace it", m_target.string()));
    }
    const auto parent = m_target.parent_path().empty() ? fs::path(".") : m_target.parent_path();
    if (!fs::is_directory(parent, ec)) {
        throw Error(fmt::format("cannot write '{}': folder '{}' does not exist",
                                m_target.string(), parent.string()));
    }
    m_temp = temp_sibling(m_target);
    if (m_kind == Kind::directory) {
        if (!fs::create_directory(m_temp, ec)) {
            throw Error(fmt::format("cannot create folder '{}': {}", m_temp.string(), ec.message()));
        }
    }
}

AtomicOutput::~AtomicOutput() {
    if (!m_done) {
        std::error_code ec;
        fs::remove_all(m_temp, ec);
    }
}

namespace {

// Flushes a file or folder to the disk, so that after the rename the final
// name never holds less than what was written, even across a power loss.
void sync_path(const fs::path& p) {
    const int fd = ::open(p.c_str(), O_RDONLY);
    if (fd < 0) {
        return;  // nothing to flush (or not ours to open): the rename still orders it
    }
    ::fsync(fd);
    ::close(fd);
}

} // namespace

void AtomicOutput::commit() {
    std::error_code ec;
    if (m_kind == Kind::file) {
        sync_path(m_temp);
    } else {
        for (const auto& e : fs::recursive_directory_iterator(m_temp, ec)) {
            if (e.is_regular_file(ec)) {
                sync_path(e.path());
            }
        }
    }
    if (m_kind == Kind::directory && fs::exists(m_target, ec)) {
        // rename() cannot replace a non-empty folder; this path is only taken with --force.
        fs::remove_all(m_target, ec);
    }
    if (std::rename(m_temp.c_str(), m_target.c_str()) != 0) {
        throw Error(fmt::format("cannot rename '{}' to '{}': {}", m_temp.string(),
                                m_target.string(), std::strerror(errno)));
    }
    m_done = true;
    sync_path(m_target.parent_path().empty() ? fs::path(".") : m_target.parent_path());
}

void AtomicOutput::keep_as(const fs::path& other) {
    std::error_code ec;
    fs::remove_all(other, ec);
    if (std::rename(m_temp.c_str(), other.c_str()) != 0) {
        throw Error(fmt::format("cannot rename '{}' to '{}': {}", m_temp.string(), other.string(),
                                std::strerror(errno)));
    }
    m_done = true;
}

std::vector<std::string> last_lines(const fs::path& path, std::size_t count) {
    std::ifstream in(path);
    std::vector<std::string> all;
    for (std::string l; std::getline(in, l);) all.push_back(std::move(l));
    if (all.size() > count) all.erase(all.begin(), all.end() - static_cast<std::ptrdiff_t>(count));
    return all;
}

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw Error(fmt::format("cannot read '{}': {}", path.string(), std::strerror(errno)));
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) {
        throw Error(fmt::format("cannot read '{}'", path.string()));
    }
    return text.str();
}

void write_file(const fs::path& path, std::string_view text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
        throw Error(fmt::format("cannot write '{}': {}", path.string(), std::strerror(errno)));
    }
}

void write_file_atomically(const fs::path& path, std::string_view text, bool force) {
    AtomicOutput out(path, force);
    write_file(out.temp_path(), text);
    out.commit();
}

} // namespace davn
