#include "app/console.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace mesosph::app {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%02ld:%02ld", s / 60, s % 60);
  return buf;
}

Console::Console(double plain_interval_s)
    : tty_(isatty(STDERR_FILENO) != 0),
      plain_interval_s_(plain_interval_s),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void Console::line(const std::string& text) {
  if (bar_visible_) std::cerr << "\r\033[K";
  std::cout << text << std::endl;
  log_ += text + "\n";
  bar_visible_ = false;
}

void Console::progress(double fraction, const std::string& label) {
  fraction = std::clamp(fraction, 0.0, 1.0);
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double done = fraction - start_fraction_;
  const double eta = done > 1e-6 ? elapsed * (1.0 - fraction) / done : -1.0;
  if (!tty_) {
    const int decile = static_cast<int>(fraction * 10.0);
    const double since_last = std::chrono::duration<double>(now - last_draw_).count();
    if (decile > last_decile_ || since_last >= plain_interval_s_) {
      last_decile_ = std::max(decile, last_decile_);
      last_draw_ = now;
      char buf[256];
      std::snprintf(buf, sizeof buf, "progress %3.0f %%  %s  elapsed %s  eta %s", 100.0 * fraction,
                    label.c_str(), format_duration(elapsed).c_str(), format_duration(eta).c_str());
      line(buf);
    }
    return;
  }
  if (now - last_draw_ < std::chrono::milliseconds(100) && fraction < 1.0) return;
  last_draw_ = now;
  constexpr int width = 30;
  const int filled = static_cast<int>(fraction * width);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '.');
  char buf[512];
  std::snprintf(buf, sizeof buf, "\r\033[K[%s] %5.1f %%  %s  eta %s", bar.c_str(), 100.0 * fraction,
                label.c_str(), format_duration(eta).c_str());
  std::cerr << buf << std::flush;
  bar_visible_ = true;
}

void Console::continue_from(std::string log, double fraction) {
  log_ = std::move(log);
  start_fraction_ = std::clamp(fraction, 0.0, 1.0);
  last_decile_ = static_cast<int>(start_fraction_ * 10.0);
}

void Console::end_progress() {
  if (bar_visible_) std::cerr << "\r\033[K" << std::flush;
  bar_visible_ = false;
}

}  // namespace mesosph::app
