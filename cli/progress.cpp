#include "cli/progress.hpp"

#include <algorithm>
#include <cstdio>
#include <fmt/core.h>
#include <unistd.h>

namespace triaxcal::cli {

ProgressLine::ProgressLine() : tty_(isatty(STDERR_FILENO) != 0) {}

void ProgressLine::update(const std::string& task, double fraction, const std::string& text) {
  const auto now = std::chrono::steady_clock::now();
  if (task != task_) {
    if (tty_ && drawn_) std::fputs("\n", stderr);
    task_ = task;
    last_decile_ = -1;
  }
  const int pct = static_cast<int>(100.0 * std::clamp(fraction, 0.0, 1.0));
  if (tty_) {
    if (drawn_ && now - last_draw_ < std::chrono::milliseconds(200) && pct < 100) return;
    const int width = 30, fill = pct * width / 100;
    fmt::print(stderr, "\r{:<14} [{}{}] {:3d}% {}\033[K", task, std::string(fill, '#'),
               std::string(width - fill, '.'), pct, text);
    std::fflush(stderr);
    drawn_ = true;
    last_draw_ = now;
  } else {
    const int decile = pct / 10;
    if (decile == last_decile_) return;
    last_decile_ = decile;
    fmt::print(stderr, "{}: {:3d}% {}\n", task, pct, text);
  }
}

void ProgressLine::finish() {
  if (tty_ && drawn_) std::fputs("\n", stderr);
  drawn_ = false;
  task_.clear();
}

}  // namespace triaxcal::cli
