// SPDX-License-Identifier: MIT
#include "formats/trajectories.hpp"

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/sha256.hpp"
#include "common/text.hpp"
#include "formats/h5.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

namespace davn::formats {

namespace fs = std::filesystem;

namespace {

bool is_h5(const fs::path& path) { return path.extension() == ".h5" || path.extension() == ".hdf5"; }

// The step a time belongs to: within half a step of it, else nullopt.
std::optional<std::size_t> step_of(double time, std::span<const double> times, double step_s) {
    const auto it = std::lower_bound(times.begin(), times.end(), time);
    std::optional<std::size_t> best;
    double gap = std::numeric_limits<double>::infinity();
    for (auto c : {it, it == times.begin() ? it : it - 1}) {
        if (c != times.end() && std::abs(*c - time) < gap) {
            gap = std::abs(*c - time);
            best = static_cast<std::size_t>(c - times.begin());
        }
    }
    if (!best || !(gap <= 0.5 * step_s)) {
        return std::nullopt;
    }
    return best;
}

std::string span_text(std::span<const double> times) {
    return times.empty() ? std::string("the trace has no step")
                         : fmt::format("the trace's steps run from {} s to {} s", times.front(), times.back());
}

// Positions gathered row by row, in any order, then laid out once the UAV
// count is known; each (step, UAV) exactly once.
class Collector {
public:
    Collector(std::string name, std::span<const double> times) : m_name(std::move(name)), m_times(times) {}

    void add(std::size_t step, std::size_t uav, double x, double y, double z, std::size_t line) {
        m_uavs = std::max(m_uavs, uav);
        m_rows.push_back({step, uav, x, y, z, line});
    }

    models::Positions finish() const {
        if (m_uavs == 0) {
            throw Error(fmt::format("cannot read {}: it holds no position", m_name));
        }
        models::Positions p;
        p.uavs = m_uavs;
        const auto n = m_times.size() * m_uavs;
        p.x_m.resize(n);
        p.y_m.resize(n);
        p.z_m.resize(n);
        std::vector<std::size_t> line_of(n, 0);
        for (const auto& r : m_rows) {
            const auto k = r.step * m_uavs + r.uav - 1;
            if (line_of[k] != 0) {
                throw Error(fmt::format("cannot use the position at {}:{}: UAV {} at step {} (t = {} s) is given "
                                        "already at line {}",
                                        m_name, r.line, r.uav, r.step, m_times[r.step], line_of[k]));
            }
            line_of[k] = r.line;
            p.x_m[k] = r.x;
            p.y_m[k] = r.y;
            p.z_m[k] = r.z;
        }
        for (std::size_t k = 0; k < n; ++k) {
            if (line_of[k] == 0) {
                const auto t = k / m_uavs;
                throw Error(fmt::format("cannot use {}: UAV {} has no position at step {} (t = {} s); every UAV "
                                        "1..{} needs one at every step of the trace",
                                        m_name, k % m_uavs + 1, t, m_times[t], m_uavs));
            }
        }
        return p;
    }

private:
    struct Row {
        std::size_t step, uav;
        double x, y, z;
        std::size_t line;
    };
    std::string m_name;
    std::span<const double> m_times;
    std::size_t m_uavs = 0;
    std::vector<Row> m_rows;
};

void check_values(double x, double y, double z, const std::string& where) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
        throw Error(fmt::format("cannot use the position at {}: ({}, {}, {}) is not finite", where, x, y, z));
    }
    if (!(z > 0.0)) {
        throw Error(fmt::format("cannot use the position at {}: z = {} must be above 0 (vehicles are at z = 0)", where,
                                z));
    }
}

std::vector<std::string_view> split(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t at = 0;
    for (;;) {
        const auto comma = line.find(',', at);
        out.push_back(line.substr(at, comma == std::string_view::npos ? std::string_view::npos : comma - at));
        if (comma == std::string_view::npos) return out;
        at = comma + 1;
    }
}

std::string_view strip(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '"')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '"' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

double number(std::string_view text, const char* column, const std::string& where) {
    const auto s = strip(text);
    double v = 0.0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || p != s.data() + s.size()) {
        throw Error(fmt::format("cannot parse {} at {}: '{}' is not a number", column, where, s));
    }
    return v;
}

models::Positions read_csv(const fs::path& path, const std::string& text, std::span<const double> times,
                           double step_s) {
    const auto name = path.filename().string();
    const auto lines = split_lines(text);
    if (lines.empty() || strip(lines.front()).empty()) {
        throw Error(fmt::format("cannot read {}: empty; a trajectory file starts with the header time,uav,x,y,z", name));
    }
    const auto header = split(lines.front());
    const char* wanted[] = {"time", "uav", "x", "y", "z"};
    std::size_t col[5];
    for (std::size_t k = 0; k < 5; ++k) {
        const auto it = std::find_if(header.begin(), header.end(), [&](auto h) { return strip(h) == wanted[k]; });
        if (it == header.end()) {
            std::vector<std::string> got;
            for (const auto h : header) got.emplace_back(strip(h));
            throw Error(fmt::format("cannot read {}:1: the header must name the columns time, uav, x, y, z; it names "
                                    "{}",
                                    name, fmt::join(got, ", ")));
        }
        col[k] = static_cast<std::size_t>(it - header.begin());
    }
    Collector positions(name, times);
    for (std::size_t l = 1; l < lines.size(); ++l) {
        if (strip(lines[l]).empty()) continue;
        const auto where = fmt::format("{}:{}", name, l + 1);
        const auto f = split(lines[l]);
        if (f.size() != header.size()) {
            throw Error(fmt::format("cannot parse {}: {} fields where the header has {}", where, f.size(),
                                    header.size()));
        }
        const double time = number(f[col[0]], "time", where);
        const double uav = number(f[col[1]], "uav", where);
        const double x = number(f[col[2]], "x", where), y = number(f[col[3]], "y", where),
                     z = number(f[col[4]], "z", where);
        if (!(uav >= 1 && uav <= static_cast<double>(models::max_uavs)) || uav != std::floor(uav)) {
            throw Error(fmt::format("cannot use the position at {}: uav {} is not a UAV number 1..{} (as a dataset's "
                                    "/uav)",
                                    where, uav, models::max_uavs));
        }
        check_values(x, y, z, where);
        const auto step = step_of(time, times, step_s);
        if (!step) {
            throw Error(fmt::format("cannot use the position at {}: time {} s is no step of the trace (within half a "
                                    "step, {} s; {})",
                                    where, time, 0.5 * step_s, span_text(times)));
        }
        positions.add(*step, static_cast<std::size_t>(uav), x, y, z, l + 1);
    }
    return positions.finish();
}

models::Positions read_h5(const fs::path& path, std::span<const double> times, double step_s) {
    const auto name = path.filename().string();
    const auto file = h5::File::open(path);
    const auto time_ds = file.root().open_dataset("/time");
    const auto pos_ds = file.root().open_dataset("/position");
    const auto time = time_ds.read<double>();
    const auto d = pos_ds.dims();
    if (d.size() != 3 || d[2] != 3 || d[0] != time.size() || d[1] < 1 || d[1] > models::max_uavs) {
        throw Error(fmt::format("cannot read {}: /position must be [T, U, 3] with T = {} (the length of /time) and "
                                "1 <= U <= {}; it is [{}]",
                                name, time.size(), models::max_uavs, fmt::join(d, ", ")));
    }
    if (time.size() != times.size()) {
        throw Error(fmt::format("cannot use {}: /time has {} steps, the trace {}", name, time.size(), times.size()));
    }
    const auto xyz = pos_ds.read<double>();
    models::Positions p;
    p.uavs = static_cast<std::size_t>(d[1]);
    for (std::size_t t = 0; t < time.size(); ++t) {
        const auto step = step_of(time[t], times, step_s);
        if (!step || *step != t) {
            throw Error(fmt::format("cannot use {}:/time: element {} = {} s is not step {} of the trace (at {} s, "
                                    "within half a step)",
                                    name, t, time[t], t, times[t]));
        }
        for (std::size_t i = 0; i < p.uavs; ++i) {
            const auto at = (t * p.uavs + i) * 3;
            check_values(xyz[at], xyz[at + 1], xyz[at + 2],
                         fmt::format("{}:/position[{}, {}]", name, t, i));
            p.x_m.push_back(xyz[at]);
            p.y_m.push_back(xyz[at + 1]);
            p.z_m.push_back(xyz[at + 2]);
        }
    }
    return p;
}

} // namespace

TrajectoryFile read_trajectories(const fs::path& path, std::span<const double> step_times, double step_s) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        throw Error(fmt::format("cannot read trajectories '{}': no such file", path.string()));
    }
    TrajectoryFile f;
    f.name = path.filename().string();
    f.sha256 = sha256_file(path);
    f.positions = is_h5(path) ? read_h5(path, step_times, step_s) : read_csv(path, read_file(path), step_times, step_s);
    return f;
}

void write_trajectories(const fs::path& path, std::span<const double> times, const models::Positions& p,
                        bool force) {
    if (p.steps() != times.size()) {
        throw Error(fmt::format("cannot write {}: {} steps of positions for {} step times", path.string(), p.steps(),
                                times.size()));
    }
    const auto U = p.uavs;
    AtomicOutput out(path, force);
    if (is_h5(path)) {
        auto file = h5::File::create(out.temp_path());
        auto& root = file.root();
        auto t = root.write("time", std::span<const double>(times));
        t.set_attr("units", "s");
        std::vector<double> xyz;
        xyz.reserve(times.size() * U * 3);
        for (std::size_t k = 0; k < times.size() * U; ++k) {
            xyz.insert(xyz.end(), {p.x_m[k], p.y_m[k], p.z_m[k]});
        }
        auto pos = root.write("position", std::span<const double>(xyz), {times.size(), U, 3});
        pos.set_attr("units", "m");
        pos.set_attr("long_name", "x, y, z of each UAV (1..U) at each step, ring frame");
        file.close();
    } else {
        std::string text = "time,uav,x,y,z\n";
        for (std::size_t t = 0; t < times.size(); ++t) {
            for (std::size_t i = 0; i < U; ++i) {
                const auto k = t * U + i;
                text += fmt::format("{},{},{},{},{}\n", times[t], i + 1, p.x_m[k], p.y_m[k], p.z_m[k]);
            }
        }
        write_file(out.temp_path(), text);
    }
    out.commit();
}

} // namespace davn::formats
