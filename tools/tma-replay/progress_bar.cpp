#include "progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "adapters/traffic/utc_time.hpp"

namespace tma::tools {

ProgressBar::ProgressBar(bool enabled, double start_s, double end_s)
    : enabled_(enabled && isatty(STDERR_FILENO) == 1), start_s_(start_s), end_s_(end_s) {}

void ProgressBar::update(double time_s, std::size_t aircraft, std::size_t samples, bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  drawn_ = true;
  constexpr int kWidth = 30;
  const double span_s = end_s_ - start_s_;
  const double done = span_s > 0 ? std::clamp((time_s - start_s_) / span_s, 0.0, 1.0) : 1.0;
  const int filled = static_cast<int>(done * kWidth);
  const std::string bar = std::string(static_cast<std::size_t>(filled), '=') +
                          std::string(static_cast<std::size_t>(kWidth - filled), ' ');
  std::fprintf(stderr, "\r[%s] %3.0f%%  %s  %3zu aircraft  %zu samples ", bar.c_str(), 100.0 * done,
               traffic::format_iso8601_utc(time_s).c_str(), aircraft, samples);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (enabled_ && drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

} // namespace tma::tools
