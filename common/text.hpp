// SPDX-License-Identifier: MIT
#pragma once

// Small text helpers shared by messages, command lines and file formats.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace davn {

std::string trim(std::string_view s);
// Lines of `text` without their '\n'; a last line without one counts too.
std::vector<std::string> split_lines(std::string_view text);

// Messages start lower-case: "Error parsing ..." from a library becomes
// "error parsing ..."; a word in capitals ("TRACE is required") stays.
std::string lower_first(std::string s);

// Milliseconds as seconds in the shortest exact decimal: "3600", "60.4",
// "0.25". The inverse of parse_seconds_ms.
std::string seconds_text(std::int64_t ms);

// "3600", "60.4", "0.4" -> milliseconds exactly. Anything else (negative,
// not a decimal, finer than 1 ms, absurdly large) is davn::UsageError
// "invalid WHAT 'TEXT': ...".
std::int64_t parse_seconds_ms(std::string_view text, std::string_view what);

// The candidate closest to `word` by edit distance, if it is close enough
// to be a likely typo (at most a third of the word's length, at least 1);
// empty otherwise. For "did you mean ...?".
std::string nearest(std::string_view word, std::span<const std::string> candidates);

// "; did you mean 'X'?" with the nearest candidate, or "" when none is near:
// the tail of a message about an unknown word ("unknown sweep key 'x' at
// s.toml:3:1; did you mean 'traffic.seeds'?").
std::string did_you_mean(std::string_view word, std::span<const std::string> candidates);

// The allowed words as a message lists them: "\"all\" or \"none\"",
// "\"report\", \"hover\" or \"greedy\"".
std::string quoted_choices(std::span<const std::string> words);

// A place in a text file as messages name it: "FILE:LINE:COLUMN", or FILE
// alone when the line is not known (0).
std::string file_place(std::string_view file, std::size_t line, std::size_t column);

// A name part from a value: letters, digits, '.', '-' and '_' kept, any
// run of others one '_' ("uav.range_m=400" -> "uav.range_m_400").
std::string slug(std::string_view s);

} // namespace davn
