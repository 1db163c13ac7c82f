// SPDX-License-Identifier: MIT
#include "common/files.hpp"

#include "common/error.hpp"
#include "common/log.hpp"

#include <fmt/format.h>

#include <algorithm>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <random>
#include <system_error>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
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

// The lock file of an output, as one absolute name: however a command
// spells the path ("runs/K", "./runs/K/"), a process finds the lock it holds.
fs::path lock_path(fs::path target) {
    target = fs::absolute(target).lexically_normal();
    if (target.filename().empty()) target = target.parent_path();
    return target.parent_path() / fmt::format(".{}.lock", target.filename().string());
}

// The locks this process holds, by lock file: its descriptor and how many
// OutputLocks share it (a command may lock an output it then writes).
struct HeldLock {
    int fd = -1;
    int count = 0;
};
std::mutex held_mutex;
std::map<fs::path, HeldLock>& held_locks() {
    static std::map<fs::path, HeldLock> held;
    return held;
}

// Locks `path` (creating it) and returns its descriptor, or -1 when `wait`
// is false and another holds it. The file may be removed by a holder that
// releases it between our open and our lock: then the lock is on a name
// no one else sees, and we take the new file's instead.
// A file system that has no locks (NFS without its lock manager, some
// FUSE ones): writers go on unlocked, and meet as docs/JOBS.md says.
constexpr int unlocked = -2;
bool no_locks(int e) { return e == ENOLCK || e == ENOSYS || e == EOPNOTSUPP || e == EINVAL; }
void warn_no_locks(const fs::path& path, int e) {
    static std::once_flag once;
    std::call_once(once, [&] {
        log_line(fmt::format("warning: cannot lock '{}' ({}): writers of this folder go on without locks",
                             path.string(), std::strerror(e)));
    });
}

int lock_file(const fs::path& path, bool wait, const std::function<void()>& waiting) {
    bool said = false;
    for (;;) {
        // Writable by all the umask allows: the writers of a shared store may be several people.
        const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
        if (fd < 0) throw Error(fmt::format("cannot open the lock '{}': {}", path.string(), std::strerror(errno)));
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
            if (no_locks(errno)) {
                warn_no_locks(path, errno);
                ::close(fd);
                return unlocked;
            }
            if (errno != EWOULDBLOCK || !wait) {
                const int e = errno;
                ::close(fd);
                if (e == EWOULDBLOCK) return -1;
                throw Error(fmt::format("cannot lock '{}': {}", path.string(), std::strerror(e)));
            }
            if (!said && waiting) waiting();
            said = true;
            int r;
            while ((r = ::flock(fd, LOCK_EX)) != 0 && errno == EINTR) {}
            if (r != 0) {
                const int e = errno;
                ::close(fd);
                throw Error(fmt::format("cannot lock '{}': {}", path.string(), std::strerror(e)));
            }
        }
        struct stat locked {}, named {};
        if (::fstat(fd, &locked) == 0 && ::stat(path.c_str(), &named) == 0 && locked.st_ino == named.st_ino &&
            locked.st_dev == named.st_dev)
            return fd;
        ::close(fd);  // released and removed meanwhile: lock the file that has the name now
    }
}

// Removes the lock file while still holding it, then releases it.
void unlock_file(const fs::path& path, int fd) {
    if (fd == unlocked) return;
    ::unlink(path.c_str());
    ::close(fd);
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

} // namespace

OutputLock::OutputLock(fs::path target, const std::function<void()>& waiting)
    : m_target(lock_path(std::move(target))) {
    {
        std::lock_guard guard(held_mutex);
        if (auto it = held_locks().find(m_target); it != held_locks().end()) {
            ++it->second.count;
            return;
        }
    }
    const int fd = lock_file(m_target, true, waiting);
    std::lock_guard guard(held_mutex);
    held_locks()[m_target] = {fd, 1};
}

OutputLock::~OutputLock() {
    std::lock_guard guard(held_mutex);
    auto it = held_locks().find(m_target);
    if (it == held_locks().end() || --it->second.count > 0) return;
    unlock_file(m_target, it->second.fd);
    held_locks().erase(it);
}

bool OutputLock::held(const fs::path& target) {
    const auto path = lock_path(target);
    {
        std::lock_guard guard(held_mutex);
        if (held_locks().contains(path)) return true;
    }
    // Read-only and without creating it: a look needs no right to write.
    // A shared lock conflicts with a writer's exclusive one.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return false;  // no writer has it: each removes it when done
    if (::flock(fd, LOCK_SH | LOCK_NB) != 0) {
        const int e = errno;
        ::close(fd);
        return e == EWOULDBLOCK;
    }
    ::unlink(path.c_str());  // a killed writer's, or a look's race with a release: either way no one's
    ::close(fd);
    return false;
}

void close_held_locks() noexcept {
    for (const auto& [path, lock] : held_locks())
        if (lock.fd >= 0) ::close(lock.fd);
}

AtomicOutput::AtomicOutput(fs::path target, bool force, Kind kind)
    : m_target(std::move(target)), m_kind(kind), m_force(force) {
    if (m_target.filename().empty()) {
        m_target = m_target.parent_path();
    }
    std::error_code ec;
    const auto parent_dir = m_target.parent_path().empty() ? fs::path(".") : m_target.parent_path();
    if (!fs::is_directory(parent_dir, ec)) {
        throw Error(fmt::format("cannot write '{}': folder '{}' does not exist", m_target.string(), parent_dir.string()));
    }
    // Before looking at the target: another writer may be making it.
    m_lock.emplace(m_target, [&] { log_line(fmt::format("davn: waiting for another writer of '{}'", m_target.string())); });
    // An empty folder holds nothing to lose (an engine may make it before
    // the job that fills it): rename() replaces it.
    const bool empty_folder = m_kind == Kind::directory && fs::is_directory(m_target, ec) && fs::is_empty(m_target, ec);
    if (fs::exists(m_target, ec) && !m_force && !empty_folder) {
        throw Error(fmt::format("'{}' exists; use --force to replace it", m_target.string()));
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
    m_lock.reset();  // after the temporary is gone: a held lock marks a live temporary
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
        const auto text = fmt::format("cannot rename '{}' to '{}': {}", m_temp.string(), m_target.string(),
                                      std::strerror(e));
        if (e == ENOTEMPTY || e == EEXIST) throw MadeMeanwhile(text + " (another writer made it meanwhile)");
        throw Error(text);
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
        // Its writer holds the output's lock while it lives (PIDs are reused: they prove nothing).
        t.alive = OutputLock::held(t.target);
        if (!t.alive && t.host != here) {
            const auto idle = fs::file_time_type::clock::now() - last_change(t.path);
            t.alive = idle < max_age;
            if (!t.alive) {
                t.why_stale = fmt::format("untouched for {} h, written on host {}, and unlocked",
                                          std::chrono::duration_cast<std::chrono::hours>(idle).count(), t.host);
            }
        } else if (!t.alive) {
            t.why_stale = fmt::format("its writer, process {} on {}, holds no lock on it: it is gone", t.pid, t.host);
        }
        out.push_back(std::move(t));
    }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
    return out;
}

std::vector<fs::path> remove_stale_locks(const fs::path& folder) {
    std::vector<fs::path> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(folder, ec)) {
        const auto name = e.path().filename().string();
        if (name.size() < 7 || name[0] != '.' || !name.ends_with(".lock")) continue;
        const auto target = folder / name.substr(1, name.size() - 6);
        if (!OutputLock::held(target)) out.push_back(target);  // held() removes a lock no one holds
    }
    std::sort(out.begin(), out.end());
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
