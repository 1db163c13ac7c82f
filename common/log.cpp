// SPDX-License-Identifier: MIT
#include "common/log.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>

namespace davn {

void log_line(std::string_view text) {
    std::fwrite(text.data(), 1, text.size(), stderr);
    std::fputc('\n', stderr);
    std::fflush(stderr);
}

bool Progress::stderr_is_terminal() noexcept { return ::isatty(STDERR_FILENO) == 1; }

Progress::Progress(std::string label, double total, std::string unit,
                   std::chrono::seconds plain_interval)
    : m_label(std::move(label)), m_unit(std::move(unit)), m_total(total),
      m_tty(stderr_is_terminal()),
      m_color(m_tty && std::getenv("NO_COLOR") == nullptr),
      m_start(std::chrono::steady_clock::now()), m_last_draw(m_start),
      m_plain_interval(plain_interval) {}

Progress::~Progress() {
    if (!m_finished && m_tty) {
        std::fputc('\n', stderr);  // leave the partial bar on its own line
    }
}

void Progress::update(double done) {
    m_done = std::clamp(done, 0.0, m_total);
    const auto now = std::chrono::steady_clock::now();
    const auto interval = m_tty ? std::chrono::milliseconds(100)
                                : std::chrono::duration_cast<std::chrono::milliseconds>(m_plain_interval);
    if (now - m_last_draw >= interval) {
        m_last_draw = now;
        draw(false);
    }
}

void Progress::finish() {
    if (m_finished) {
        return;
    }
    m_finished = true;
    draw(true);
}

void Progress::draw(bool final_line) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    const double frac = m_total > 0 ? m_done / m_total : 1.0;
    const double rate = elapsed > 0 ? m_done / elapsed : 0.0;
    const double eta = rate > 0 ? (m_total - m_done) / rate : 0.0;
    // Three significant digits, so a slow rate (0.12 jobs/s) does not print as 0.
    const auto numbers = fmt::format("{:.0f}/{:.0f} {} ({:.3g} {}/s, {} {:.0f} s)", m_done, m_total,
                                     m_unit, rate, m_unit, final_line ? "took" : "ETA",
                                     final_line ? elapsed : eta);
    if (!m_tty) {
        log("{}: {:5.1f} % {}", m_label, 100.0 * frac, numbers);
        return;
    }
    constexpr int width = 30;
    const int filled = static_cast<int>(frac * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(width - filled), '-');
    if (m_color) {
        fmt::print(stderr, "\r\x1b[2K{} \x1b[32m[{}]\x1b[0m {:5.1f} % {}", m_label, bar, 100.0 * frac, numbers);
    } else {
        fmt::print(stderr, "\r{} [{}] {:5.1f} % {}   ", m_label, bar, 100.0 * frac, numbers);
    }
    if (final_line) {
        std::fputc('\n', stderr);
    }
    std::fflush(stderr);
}

} // namespace davn
