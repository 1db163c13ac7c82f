// SPDX-License-Identifier: MIT
#include "common/files.hpp"

#include "common/error.hpp"

#include <fmt/format.h>

#include <algorithm>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <random>
#include <system_error>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

namespace davn {

namespace fs = std::filesystem;

namespace {

fs::path temp_sibling(const fs::path& target) {
    // The name only has to be unique among concurrent writers; it never
    // reaches an output, so a nondeterministic source is fine here. The host
    // and PID let a later run tell a killed writer's leftovers from a live one.
    std::random_device rd;
    const auto tag = fmt::format(".{}.tmp-{}-{}-{:08x}", target.filename().string(), host_name(),
                                 static_cast<long>(::getpid()), rd());
    return target.parent_path() / tag;
}

// The newest modification time of a file, or of anything in a folder.
// A file that vanishes meanwhile (its writer committed or removed it)
// counts as changed now.
fs::file_time_type last_change(const fs::path& p) {
    std::error_code ec;
    auto newest = fs::last_write_time(p, ec);
    if (ec) return fs::file_time_type::clock::now();
    if (fs::is_directory(p, ec)) {
        fs::recursive_directory_iterator it(p, ec), end;
        for (; !ec && it != end; it.increment(ec)) {
            std::error_code e;
            const auto t = fs::last_write_time(it->path(), e);
            if (!e && t > newest) newest = t;
        }
        if (ec) return fs::file_time_type::clock::now();
    }
    return newest;
}

// Whether PID is a process that has ended but not been reaped: a zombie
// answers kill(pid, 0) though it writes nothing, and a killed job's parent
// or init may take a while to reap it.
bool zombie(long pid) {
    std::ifstream in(fmt::format("/proc/{}/stat", pid));
    std::string stat;
    std::getline(in, stat);
    const auto close = stat.rfind(')');  // "PID (COMM) STATE ...": COMM may hold anything
    return close != std::string::npos && close + 2 < stat.size() &&
           (stat[close + 2] == 'Z' || stat[close + 2] == 'X');
}

// Whether PID runs a davn here (not another program that reused the number).
bool davn_runs(long pid) {
    if (zombie(pid)) return false;
    std::error_code ec;
    const auto exe = fs::read_symlink(fmt::format("/proc/{}/exe", pid), ec);
    if (!ec) return exe.filename().string().starts_with("davn");
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;  // not ours to read: trust the PID
}

} // namespace

AtomicOutput::AtomicOutput(fs::path target, bool force, Kind kind)
    : m_target(std::move(target)), m_kind(kind), m_force(force) {
    if (m_target.filename().empty()) {
        m_target = m_target.parent_path();
    }
    std::error_code ec;
    // An empty folder holds nothing to lose (an engine may make it before
    // the job that fills it): rename() replaces it.
    const bool empty_folder = m_kind == Kind::directory && fs::is_directory(m_target, ec) && fs::is_empty(m_target, ec);
    if (fs::exists(m_target, ec) && !m_force && !empty_folder) {
        throw Error(fmt::format("'{}' exists; use --force to replace it", m_target.string()));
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
    if (m_kind == Kind::directory && m_force && fs::exists(m_target, ec)) {
        // rename() cannot replace a non-empty folder. Unforced, a folder that
        // another writer filled meanwhile stays as it is: the rename fails.
        fs::remove_all(m_target, ec);
    }
    if (std::rename(m_temp.c_str(), m_target.c_str()) != 0) {
        const int e = errno;
        throw Error(fmt::format("cannot rename '{}' to '{}': {}{}", m_temp.string(), m_target.string(),
                                std::strerror(e),
                                e == ENOTEMPTY || e == EEXIST ? " (another writer made it meanwhile)" : ""));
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

std::string host_name() {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
    std::string h(name);
    for (auto& c : h) {
        if (c == '/' || c == '-') c = '_';  // the name's fields are split at '-'
    }
    return h;
}

std::vector<Temporary> temporaries_in(const fs::path& folder, std::chrono::seconds max_age) {
    std::vector<Temporary> out;
    std::error_code ec;
    const auto here = host_name();
    for (const auto& e : fs::directory_iterator(folder, ec)) {
        const auto name = e.path().filename().string();
        const auto at = name.rfind(".tmp-");
        if (name.size() < 2 || name[0] != '.' || at == std::string::npos || at < 2) continue;
        // ".NAME.tmp-HOST-PID-RANDOM", split from the right: HOST holds no '-'.
        const auto fields = name.substr(at + 5);
        const auto last = fields.rfind('-');
        const auto middle = last == std::string::npos ? std::string::npos : fields.rfind('-', last - 1);
        if (middle == std::string::npos) continue;
        Temporary t;
        t.path = e.path();
        t.target = folder / name.substr(1, at - 1);
        t.host = fields.substr(0, middle);
        try {
            t.pid = std::stol(fields.substr(middle + 1, last - middle - 1));
        } catch (const std::exception&) {
            continue;
        }
        if (t.host == here) {
            t.alive = davn_runs(t.pid);
            if (!t.alive) t.why_stale = fmt::format("process {} on {} is gone", t.pid, t.host);
        } else {
            const auto idle = fs::file_time_type::clock::now() - last_change(t.path);
            t.alive = idle < max_age;
            if (!t.alive) {
                t.why_stale = fmt::format("untouched for {} h, written on host {}",
                                          std::chrono::duration_cast<std::chrono::hours>(idle).count(), t.host);
            }
        }
        out.push_back(std::move(t));
    }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
    return out;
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
