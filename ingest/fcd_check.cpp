// SPDX-License-Identifier: MIT
#include "ingest/fcd_check.hpp"

#include "common/error.hpp"
#include "ingest/source.hpp"

#include <fmt/format.h>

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

// Handles every complete tag of the text; an unfinished one is carried
// over to the next piece.
class Scanner {
public:
    Scanner(FcdScan& summary, std::string name) : m_s(summary), m_name(std::move(name)) {}

    void feed(std::string_view text) {
        m_s.bytes += text.size();
        if (!m_carry.empty()) {
            // The carried tag ends at the first '>' of the new text.
            const auto gt = text.find('>');
            if (gt == std::string_view::npos) {
                m_carry.append(text);
                if (m_carry.size() > max_tag_bytes)
                    throw Error(fmt::format("cannot scan '{}': a tag longer than {} bytes", m_name, max_tag_bytes));
                return;
            }
            m_carry.append(text.substr(0, gt + 1));
            tags(m_carry);
            m_carry.clear();
            text.remove_prefix(gt + 1);
        }
        const auto used = tags(text);
        m_carry.assign(text.substr(used));
    }

private:
    static constexpr std::size_t max_tag_bytes = 1 << 20;

    // Returns how many bytes were used: up to the last unfinished tag.
    std::size_t tags(std::string_view text) {
        std::size_t pos = 0;
        while (true) {
            const auto lt = text.find('<', pos);
            if (lt == std::string_view::npos) return text.size();
            const auto gt = text.find('>', lt);
            if (gt == std::string_view::npos) return lt;
            tag(text.substr(lt + 1, gt - lt - 1));
            pos = gt + 1;
        }
    }

    void tag(std::string_view t) {
        if (t.starts_with("vehicle ")) {
            vehicle(t);
        } else if (t.starts_with("timestep")) {
            std::string_view v;
            std::int64_t ms = 0;
            if (!attribute(t, " time=\"", v) || !decimal_ms(v, ms)) {
                throw Error(fmt::format("cannot read the time of timestep {} in '{}'", m_s.times_ms.size() + 1,
                                        m_name));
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
            throw Error(fmt::format("cannot read x, y of vehicle record {} in '{}'", m_s.records, m_name));
        }
        const double r = std::hypot(x, y);
        if (m_s.records == 1) {
            m_s.radius_min_m = m_s.radius_max_m = r;
            m_s.x_min_m = m_s.x_max_m = x;
            m_s.y_min_m = m_s.y_max_m = y;
        } else {
            m_s.radius_min_m = std::min(m_s.radius_min_m, r);
            m_s.radius_max_m = std::max(m_s.radius_max_m, r);
            m_s.x_min_m = std::min(m_s.x_min_m, x);
            m_s.x_max_m = std::max(m_s.x_max_m, x);
            m_s.y_min_m = std::min(m_s.y_min_m, y);
            m_s.y_max_m = std::max(m_s.y_max_m, y);
        }
    }

    FcdScan& m_s;
    std::string m_name;
    std::string m_carry;  // an unfinished tag, from its '<'
};

} // namespace

struct FcdScanner::Impl {
    FcdScan summary;
    Scanner scanner;
    explicit Impl(std::string name) : scanner(summary, std::move(name)) {}
};

FcdScanner::FcdScanner(std::string name) : m_impl(std::make_unique<Impl>(std::move(name))) {}
FcdScanner::~FcdScanner() = default;
void FcdScanner::feed(std::string_view text) { m_impl->scanner.feed(text); }
const FcdScan& FcdScanner::finish() { return m_impl->summary; }

FcdScan scan_fcd(const std::filesystem::path& path) {
    ByteStream in(path, false);
    FcdScanner scanner(path.string());
    bool intact = true;
    std::string buf(1 << 20, '\0');
    for (;;) {
        std::size_t n = 0;
        try {
            n = in.read(buf.data(), buf.size());
        } catch (const Error&) {
            intact = false;  // corrupt gzip data: the scan ends where it became unreadable
        }
        if (n == 0) break;
        scanner.feed(std::string_view(buf.data(), n));
    }
    auto summary = scanner.finish();
    summary.intact = intact && !(in.gzip() && in.gzip_truncated());
    return summary;
}

} // namespace davn::ingest
