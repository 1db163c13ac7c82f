// SPDX-License-Identifier: MIT
#pragma once

#include <fmt/format.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

namespace davn {

// Logs go to stderr; data goes to files or stdout.
void log_line(std::string_view text);

template <typename... Args>
void log(fmt::format_string<Args...> f, Args&&... args) {
    log_line(fmt::format(f, std::forward<Args>(args)...));
}

template <typename... Args>
void warn(fmt::format_string<Args...> f, Args&&... args) {
    log_line("warning: " + fmt::format(f, std::forward<Args>(args)...));
}

// Progress over a known total (simulated seconds, jobs, ...). On a terminal it
// redraws one bar with rate and ETA (plain when NO_COLOR is set); otherwise
// it prints a plain line at most every `plain_interval`.
class Progress {
public:
    Progress(std::string label, double total, std::string unit,
             std::chrono::seconds plain_interval = std::chrono::seconds(10));
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    void update(double done);
    void finish();

    static bool stderr_is_terminal() noexcept;

private:
    void draw(bool final_line);

    std::string m_label;
    std::string m_unit;
    double m_total;
    double m_done = 0.0;
    bool m_tty;
    bool m_color;
    bool m_finished = false;
    std::chrono::steady_clock::time_point m_start;
    std::chrono::steady_clock::time_point m_last_draw;
    std::chrono::seconds m_plain_interval;
};

} // namespace davn
