// SPDX-License-Identifier: MIT
#include "release/archive.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/process.hpp"

#include <fmt/format.h>

namespace davn::release {

void write_archive(const std::filesystem::path& dir, const std::filesystem::path& archive, const std::string& top,
                   std::int64_t mtime, bool force) {
    const auto tar = find_program("tar");
    if (tar.empty()) throw Error("cannot write an archive: no 'tar' on PATH (Debian package tar)");
    AtomicOutput out(archive, force);
    Command c;
    c.program = tar;
    c.args = {"--create",
              "--file=" + out.temp_path().string(),
              "--format=gnu",
              "--sort=name",
              fmt::format("--mtime=@{}", mtime),
              "--owner=0",
              "--group=0",
              "--numeric-owner",
              "--mode=u=rwX,go=rX",
              "--no-acls",
              "--no-xattrs",
              "--use-compress-program=gzip -n",
              "--transform=s|^\\.|" + top + "|",
              "-C",
              dir.string(),
              "."};
    const auto r = capture(c);
    if (!r.status.ok()) {
        throw Error(fmt::format("cannot write '{}': tar ended with {}: {}", archive.string(), r.status.text(), r.output));
    }
    out.commit();
}

} // namespace davn::release
