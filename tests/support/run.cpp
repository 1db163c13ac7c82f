// SPDX-License-Identifier: MIT
#include "tests/support/run.hpp"


#include "common/process.hpp"

#include <fstream>
#include <vector>
#include <zlib.h>
#include <sstream>
#include <stdexcept>

namespace davn::test {

std::string gunzip(const std::string& gz) {
    z_stream z{};
    if (inflateInit2(&z, 15 + 32) != Z_OK) throw std::runtime_error("gunzip: cannot start zlib");
    std::string out;
    std::vector<char> buf(1 << 16);
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(gz.data()));
    z.avail_in = static_cast<uInt>(gz.size());
    while (z.avail_in > 0) {
        z.next_out = reinterpret_cast<Bytef*>(buf.data());
        z.avail_out = static_cast<uInt>(buf.size());
        const int rc = inflate(&z, Z_NO_FLUSH);
        out.append(buf.data(), buf.size() - z.avail_out);
        if (rc == Z_STREAM_END) {
            inflateReset(&z);  // another member may follow
        } else if (rc != Z_OK) {
            inflateEnd(&z);
            throw std::runtime_error("gunzip: corrupt gzip data");
        }
    }
    inflateEnd(&z);
    return out;
}


namespace fs = std::filesystem;

RunResult run(const std::string& program, const std::vector<std::string>& args,
              const std::vector<std::string>& extra_env) {
    TempDir capture("davn-run");
    Command c;
    c.program = program.find('/') == std::string::npos ? find_program(program) : fs::path(program);
    if (c.program.empty()) {
        throw std::runtime_error("cannot find " + program);
    }
    c.args = args;
    c.stdout_file = capture / "out";
    c.stderr_file = capture / "err";
    for (const auto& e : extra_env) {
        const auto eq = e.find('=');
        if (eq == std::string::npos) {
            c.env.emplace_back(e, std::nullopt);
        } else {
            c.env.emplace_back(e.substr(0, eq), e.substr(eq + 1));
        }
    }
    RunResult r;
    r.status = Process::start(c).wait().shell_code();
    r.out = read_file(capture / "out");
    r.err = read_file(capture / "err");
    return r;
}

RunResult run_davn(const std::vector<std::string>& args, const std::vector<std::string>& extra_env) {
    return run(DAVN_BINARY, args, extra_env);
}

TempDir::TempDir(const std::string& tag) {
    std::string templ = (fs::temp_directory_path() / (tag + "-XXXXXX")).string();
    if (::mkdtemp(templ.data()) == nullptr) {
        throw std::runtime_error("cannot create temp dir");
    }
    m_path = templ;
}

TempDir::~TempDir() {
    std::error_code ec;
    fs::remove_all(m_path, ec);
}

fs::path source_dir() { return DAVN_SOURCE_DIR; }
fs::path davn_binary() { return DAVN_BINARY; }

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw std::runtime_error("cannot read " + path.string());
    }
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void write_file(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) {
        throw std::runtime_error("cannot write " + path.string());
    }
}

std::string short_sweep_text(const std::string& grid) {
    return "name = \"t\"\n[traffic]\ndensities = [10]\nseeds = [3]\nduration = 20\n[replay]\nconfig = \"" +
           (source_dir() / "data/configs/report.toml").string() + "\"\n[replay.grid]\n" + grid + "\n";
}

} // namespace davn::test
