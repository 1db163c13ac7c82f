// SPDX-License-Identifier: MIT
#pragma once

#include "common/error.hpp"

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

// Files: outputs written atomically, and whole-file reads and writes.
namespace davn {

// The lock of one output while it is made: an exclusive flock(2) on a
// sibling ".NAME.lock", held by the writer from before it looks at the
// output until after it committed or gave up, and released by the kernel
// when the writer dies, so a killed writer never blocks anyone. Two writers
// of one output never make it at once where locks are honoured (any local
// file system; NFS with its lock manager, docs/JOBS.md). A process may take
// the lock of an output it holds again (the count goes up). The lock file
// is removed when the lock is released.
class OutputLock {
public:
    // Waits for the lock; `waiting` is called once first if another writer holds it.
    explicit OutputLock(std::filesystem::path target, const std::function<void()>& waiting = {});
    ~OutputLock();
    OutputLock(const OutputLock&) = delete;
    OutputLock& operator=(const OutputLock&) = delete;

    // Whether some writer (this process included) holds the lock of `target`
    // now. Looks only: it opens an existing lock file read-only, and removes
    // it when no one holds it and the folder lets it.
    static bool held(const std::filesystem::path& target);

private:
    std::filesystem::path m_target;
};

// In a child forked without exec: closes the descriptors of the parent's
// locks (the parent keeps them; the child must not hold them after it).
void close_held_locks() noexcept;

// A file or folder written under a temporary sibling name and renamed to its
// final name only by commit(), so a failed or killed run never leaves a
// half-written output under the final name. Without commit() the temporary
// is removed on destruction. It holds the output's OutputLock for its life:
// a second writer of the same output waits (saying so on stderr) until the
// first has committed or given up, then finds its output, or makes it.
class AtomicOutput {
public:
    enum class Kind { file, directory };

    // Refuses (davn::Error) an existing target unless `force`, or for a
    // folder, unless it is empty.
    AtomicOutput(std::filesystem::path target, bool force, Kind kind = Kind::file);
    ~AtomicOutput();
    AtomicOutput(const AtomicOutput&) = delete;
    AtomicOutput& operator=(const AtomicOutput&) = delete;

    const std::filesystem::path& temp_path() const noexcept { return m_temp; }
    const std::filesystem::path& target() const noexcept { return m_target; }

    // Renames the temporary over the target (replacing it when forced).
    void commit();
    // Keeps the temporary under another name (for diagnosis) instead.
    void keep_as(const std::filesystem::path& other);

private:
    std::filesystem::path m_target;
    std::optional<OutputLock> m_lock;
    std::filesystem::path m_temp;
    Kind m_kind;
    bool m_force;
    bool m_done = false;
};

// A folder another writer committed between this writer's look and its
// rename (where locks are not honoured): what it made is there.
class MadeMeanwhile : public Error {
public:
    using Error::Error;
};

// The whole content of a file; davn::Error naming it when it cannot be read.
std::string read_file(const std::filesystem::path& path);

// Writes `text` to `path` through an AtomicOutput (replacing an existing
// file when `force`).
void write_file_atomically(const std::filesystem::path& path, std::string_view text, bool force = true);

// Writes `text` to `path` directly (for files inside a folder that is
// itself an AtomicOutput); davn::Error naming it on failure.
void write_file(const std::filesystem::path& path, std::string_view text);

// The last `count` lines of a text file (a log's end, for a message); none
// when it cannot be read.
std::vector<std::string> last_lines(const std::filesystem::path& path, std::size_t count);

// A temporary an AtomicOutput left in `folder`: its name records the host
// and PID of the writer (".NAME.tmp-HOST-PID-RANDOM").
struct Temporary {
    std::filesystem::path path;
    std::filesystem::path target;  // the final name it was written for
    std::string host;
    long pid = 0;
    bool alive = false;       // its writer runs, or (on another host) it changed within max_age
    std::string why_stale;    // "process 123 on h is gone", "untouched for 26 h on host h"
};

// The temporaries in `folder` (not below it). A temporary is alive while
// its output's OutputLock is held: its writer runs. One written on another
// host (a shared file system, whose locks may not be honoured here) also
// counts as alive until nothing in it changed for `max_age`.
std::vector<Temporary> temporaries_in(const std::filesystem::path& folder, std::chrono::seconds max_age);

// Removes the lock files in `folder` (not below it) that no writer holds:
// those of writers killed between their commit and their release. Returns
// the outputs they were for.
std::vector<std::filesystem::path> remove_stale_locks(const std::filesystem::path& folder);

// This machine's host name, as temporaries record it.
std::string host_name();

} // namespace davn
