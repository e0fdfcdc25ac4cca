#include "progress_bar.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace tma::study {

ProgressBar::ProgressBar(std::ostream& out, bool redraw, int windows) : out_(out), redraw_(redraw), windows_(windows) {}

std::string ProgressBar::bar(double share, int width) {
  const int full = std::clamp(static_cast<int>(share * width + 1e-9), 0, width);
  return "[" + std::string(static_cast<std::size_t>(full), '#') + std::string(static_cast<std::size_t>(width - full), '-') +
         "]";
}

void ProgressBar::begin_window(int index, const std::string& label, int flights, int max_steps) {
  index_ = index;
  label_ = label;
  flights_ = flights;
  max_steps_ = std::max(1, max_steps);
  next_quarter_ = 1;
  start_ = std::chrono::steady_clock::now();
  if (!redraw_) {
    out_ << "window " << index_ << "/" << windows_ << " " << label_ << ": " << flights_ << " flights, up to "
         << max_steps_ << " steps\n"
         << std::flush;
  }
}

void ProgressBar::draw(const StepLog& l) {
  const double share = static_cast<double>(l.step + 1) / max_steps_;
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::ostringstream s;
  s << "window " << index_ << "/" << windows_ << " " << std::left << std::setw(7) << label_ << std::right << " "
    << bar(share, 30) << " step " << std::setw(4) << l.step + 1 << "/" << max_steps_ << "  " << std::setw(2)
    << l.active << " of " << flights_ << " flights in the air  " << std::fixed << std::setprecision(0) << elapsed_s
    << " s";
  if (l.separation_losses > 0) s << "  losses " << l.separation_losses;
  out_ << s.str();
}

void ProgressBar::step(const StepLog& l) {
  if (redraw_) {
    out_ << "\r\033[K";
    draw(l);
    out_ << std::flush;
    return;
  }
  // Plain lines: one per quarter of the steps reached.
  const double share = static_cast<double>(l.step + 1) / max_steps_;
  if (share * 4 < next_quarter_) return;
  while (share * 4 >= next_quarter_) ++next_quarter_;
  draw(l);
  out_ << "\n" << std::flush;
}

void ProgressBar::end_window(const std::string& result) {
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // Formatted apart, so the shared stream keeps its own precision.
  std::ostringstream s;
  s << "window " << index_ << "/" << windows_ << " " << label_ << " done in " << std::fixed << std::setprecision(0)
    << elapsed_s << " s: " << result << "\n";
  if (redraw_) out_ << "\r\033[K";
  out_ << s.str() << std::flush;
}

} // namespace tma::study
