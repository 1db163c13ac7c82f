// SPDX-License-Identifier: MIT
#include "ingest/fcd_check.hpp"

#include "common/error.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>

namespace davn::ingest {

namespace {

// The value of attribute `name` (given as ` name="`) inside one tag.
bool attribute(std::string_view tag, std::string_view key, std::string_view& value) {
    const auto at = tag.find(key);
    if (at == std::string_view::npos) {
        return false;
    }
    const auto start = at + key.size();
    const auto end = tag.find('"', start);
    if (end == std::string_view::npos) {
        return false;
    }
    value = tag.substr(start, end - start);
    return true;
}

// "123.40" -> 123400 exactly, without going through a binary float.
bool decimal_ms(std::string_view s, std::int64_t& ms) {
    bool negative = false;
    if (!s.empty() && s.front() == '-') {
        negative = true;
        s.remove_prefix(1);
    }
    const auto dot = s.find('.');
    const auto whole = s.substr(0, dot);
    if (whole.empty()) {
        return false;
    }
    std::int64_t v = 0;
    for (char c : whole) {
        if (c < '0' || c > '9') {
            return false;
        }
        v = v * 10 + (c - '0');
    }
    std::int64_t frac = 0;
    if (dot != std::string_view::npos) {
        const auto digits = s.substr(dot + 1);
        for (std::size_t i = 0; i < digits.size(); ++i) {
            const char c = digits[i];
            if (c < '0' || c > '9') {
                return false;
            }
            if (i < 3) {
                frac = frac * 10 + (c - '0');
            } else if (c != '0') {
                return false;  // finer than a millisecond
            }
        }
        for (std::size_t i = digits.size(); i < 3; ++i) {
            frac *= 10;
        }
    }
    ms = (negative ? -1 : 1) * (v * 1000 + frac);
    return true;
}

bool parse_double(std::string_view s, double& out) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

class Scanner {
public:
    Scanner(FcdScan& summary, const std::filesystem::path& path)
        : m_s(summary), m_path(path) {}

    // Handles every complete tag in `text`; returns how many bytes were used
    // (the rest is an unfinished tag to carry into the next chunk).
    std::size_t feed(std::string_view text, bool last) {
        std::size_t pos = 0;
        while (true) {
            const auto lt = text.find('<', pos);
            if (lt == std::string_view::npos) {
                return text.size();
            }
            const auto gt = text.find('>', lt);
            if (gt == std::string_view::npos) {
                return last ? text.size() : lt;
            }
            tag(text.substr(lt + 1, gt - lt - 1));
            pos = gt + 1;
        }
    }

private:
    void tag(std::string_view t) {
        if (t.starts_with("vehicle ")) {
            vehicle(t);
        } else if (t.starts_with("timestep")) {
            std::string_view v;
            std::int64_t ms = 0;
            if (!attribute(t, " time=\"", v) || !decimal_ms(v, ms)) {
                throw Error(fmt::format("cannot read the time of timestep {} in '{}'",
                                        m_s.times_ms.size() + 1, m_path.string()));
            }
            m_s.times_ms.push_back(ms);
            m_s.vehicles.push_back(0);
        } else if (t == "/fcd-export") {
            m_s.closed = true;
        }
    }

    void vehicle(std::string_view t) {
        ++m_s.records;
        if (!m_s.vehicles.empty()) {
            ++m_s.vehicles.back();
        }
        std::string_view xs, ys;
        double x = 0.0, y = 0.0;
        if (!attribute(t, " x=\"", xs) || !attribute(t, " y=\"", ys) || !parse_double(xs, x) ||
            !parse_double(ys, y)) {
            throw Error(fmt::format("cannot read x, y of vehicle record {} in '{}'", m_s.records,
                                    m_path.string()));
        }
        const double r = std::hypot(x, y);
        if (m_s.records == 1) {
            m_s.radius_min_m = m_s.radius_max_m = r;
        } else {
            m_s.radius_min_m = std::min(m_s.radius_min_m, r);
            m_s.radius_max_m = std::max(m_s.radius_max_m, r);
        }
    }

    FcdScan& m_s;
    const std::filesystem::path& m_path;
};

} // namespace

FcdScan scan_fcd(const std::filesystem::path& path) {
    FcdScan summary;
    gzFile gz = ::gzopen(path.c_str(), "rb");
    if (gz == nullptr) {
        throw Error(fmt::format("cannot open '{}': {}", path.string(), std::strerror(errno)));
    }
    ::gzbuffer(gz, 1 << 18);
    Scanner scanner(summary, path);
    constexpr std::size_t chunk = 1 << 20;
    std::string buf(chunk + 4096, '\0');
    std::size_t carry = 0;
    try {
        while (true) {
            if (carry >= chunk) {
                throw Error(fmt::format("cannot scan '{}': a tag longer than {} bytes",
                                        path.string(), chunk));
            }
            const int n = ::gzread(gz, buf.data() + carry, static_cast<unsigned>(chunk - carry));
            if (n < 0) {
                summary.intact = false;
            }
            const std::size_t got = n > 0 ? static_cast<std::size_t>(n) : 0;
            summary.bytes += got;
            const bool last = got == 0;
            const std::string_view text(buf.data(), carry + got);
            const std::size_t used = scanner.feed(text, last);
            if (last) {
                break;
            }
            carry = text.size() - used;
            std::memmove(buf.data(), buf.data() + used, carry);
        }
        int err = Z_OK;
        ::gzerror(gz, &err);
        if (err != Z_OK && err != Z_STREAM_END) {
            summary.intact = false;
        }
    } catch (...) {
        ::gzclose(gz);
        throw;
    }
    ::gzclose(gz);
    return summary;
}

} // namespace davn::ingest
