// SPDX-License-Identifier: MIT
#include "common/text.hpp"

#include "common/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <limits>

namespace davn {

std::string trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) {
        s.remove_prefix(1);
    }
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) {
        s.remove_suffix(1);
    }
    return std::string(s);
}

std::vector<std::string> split_lines(std::string_view text) {
    std::vector<std::string> lines;
    std::size_t pos = 0;
    while (pos < text.size()) {
        auto nl = text.find('\n', pos);
        if (nl == std::string_view::npos) {
            nl = text.size();
        }
        lines.emplace_back(text.substr(pos, nl - pos));
        pos = nl + 1;
    }
    return lines;
}

std::string lower_first(std::string s) {
    // "TRACE is required" names a placeholder: leave words in capitals alone.
    const bool capitals = s.size() > 1 && s[1] >= 'A' && s[1] <= 'Z';
    if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z' && !capitals) {
        s[0] = static_cast<char>(s[0] - 'A' + 'a');
    }
    return s;
}

std::string seconds_text(std::int64_t ms) {
    const char* sign = ms < 0 ? "-" : "";
    const auto a = ms < 0 ? -ms : ms;
    const auto whole = a / 1000, frac = a % 1000;
    if (frac == 0) {
        return fmt::format("{}{}", sign, whole);
    }
    auto digits = fmt::format("{:03}", frac);
    while (digits.back() == '0') {
        digits.pop_back();
    }
    return fmt::format("{}{}.{}", sign, whole, digits);
}

std::int64_t parse_seconds_ms(std::string_view text, std::string_view what) {
    const std::string t = trim(text);
    const auto bad = [&](std::string_view why) {
        return UsageError(fmt::format("invalid {} '{}': {}", what, text, why));
    };
    const bool digits_and_dot = !t.empty() && std::all_of(t.begin(), t.end(), [](char c) {
        return (c >= '0' && c <= '9') || c == '.';
    });
    if (!digits_and_dot || std::count(t.begin(), t.end(), '.') > 1 || t == ".") {
        throw bad("expected seconds as a non-negative decimal");
    }
    const auto dot = t.find('.');
    const std::string whole = t.substr(0, dot);
    const std::string frac = dot == std::string::npos ? "" : t.substr(dot + 1);
    if (whole.size() > 12) {
        throw bad("too large");
    }
    std::int64_t ms = 0;
    for (const char c : whole) {
        ms = ms * 10 + (c - '0');
    }
    ms *= 1000;
    std::int64_t scale = 100;
    for (std::size_t i = 0; i < frac.size(); ++i) {
        const int d = frac[i] - '0';
        if (i < 3) {
            ms += d * scale;
            scale /= 10;
        } else if (d != 0) {
            throw bad("finer than a millisecond");
        }
    }
    return ms;
}

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) {
        row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

} // namespace

std::string nearest(std::string_view word, std::span<const std::string> candidates) {
    std::size_t best = std::numeric_limits<std::size_t>::max();
    std::string found;
    for (const auto& c : candidates) {
        const auto d = edit_distance(word, c);
        if (d < best) {
            best = d;
            found = c;
        }
    }
    const std::size_t limit = std::max<std::size_t>(1, word.size() / 3);
    return best <= limit ? found : std::string();
}

std::string did_you_mean(std::string_view word, std::span<const std::string> candidates) {
    const auto near = nearest(word, candidates);
    return near.empty() ? std::string() : fmt::format("; did you mean '{}'?", near);
}

std::string quoted_choices(std::span<const std::string> words) {
    std::string out;
    for (std::size_t i = 0; i < words.size(); ++i) {
        if (i > 0) out += i + 1 == words.size() ? " or " : ", ";
        out += fmt::format("\"{}\"", words[i]);
    }
    return out;
}

std::string file_place(std::string_view file, std::size_t line, std::size_t column) {
    return line == 0 ? std::string(file) : fmt::format("{}:{}:{}", file, line, column);
}

std::string slug(std::string_view s) {
    std::string out;
    for (const char c : s) {
        const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_';
        if (keep) out += c;
        else if (!out.empty() && out.back() != '_') out += '_';
    }
    while (!out.empty() && out.back() == '_') out.pop_back();
    return out;
}

} // namespace davn
