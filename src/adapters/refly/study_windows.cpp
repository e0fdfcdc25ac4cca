#include "study_windows.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "adapters/traffic/utc_time.hpp"

namespace tma::refly {
namespace {

/// One candidate: a start bin, its aircraft-bins and its peak.
struct Candidate {
  int first = 0;
  long load = 0;
  int peak = 0;
};

std::vector<Candidate> candidates(const std::vector<int>& active, int bins) {
  std::vector<Candidate> c;
  const int n = static_cast<int>(active.size());
  if (bins <= 0 || bins > n) return c;
  for (int s = 0; s + bins <= n; ++s) {
    Candidate k{s, 0, 0};
    for (int i = s; i < s + bins; ++i) {
      k.load += active[static_cast<std::size_t>(i)];
      k.peak = std::max(k.peak, active[static_cast<std::size_t>(i)]);
    }
    c.push_back(k);
  }
  return c;
}

bool overlaps(const Candidate& c, int bins, const std::vector<StudyWindow>& chosen) {
  for (const StudyWindow& w : chosen) {
    if (c.first < w.first_bin + w.bins && w.first_bin < c.first + bins) return true;
  }
  return false;
}

StudyWindow make_window(const ConcurrencySeries& s, WindowKind kind, int rank, const Candidate& c, int bins,
                        const std::string& rule) {
  StudyWindow w;
  w.kind = kind;
  w.rank = rank;
  w.first_bin = c.first;
  w.bins = bins;
  w.from_s = s.bin_start_s(c.first);
  w.to_s = s.bin_start_s(c.first + bins);
  w.mean_active = static_cast<double>(c.load) / bins;
  w.peak_active = c.peak;
  std::ostringstream why;
  why << std::fixed << std::setprecision(1) << rule << ": " << traffic::format_iso8601_utc(w.from_s) << " to "
      << traffic::format_iso8601_utc(w.to_s) << ", " << w.mean_active << " aircraft active on average, peak "
      << w.peak_active;
  w.why = why.str();
  return w;
}

/// The best candidate by `better` that overlaps none chosen and passes `admit`.
template <class Admit, class Better>
const Candidate* pick(const std::vector<Candidate>& cs, int bins, const std::vector<StudyWindow>& chosen, Admit admit,
                      Better better) {
  const Candidate* best = nullptr;
  for (const Candidate& c : cs) {
    if (!admit(c) || overlaps(c, bins, chosen)) continue;
    if (best == nullptr || better(c, *best)) best = &c;  // strict: ties keep the earliest
  }
  return best;
}

} // namespace

const char* to_string(WindowKind kind) { return kind == WindowKind::Quiet ? "quiet" : "busy"; }

std::string StudyWindow::label() const { return std::string(to_string(kind)) + " " + std::to_string(rank); }

std::vector<StudyWindow> choose_windows(const ConcurrencySeries& s, const WindowChoiceSettings& cfg) {
  const auto bins_of = [&](int minutes) { return static_cast<int>(std::lround(minutes * 60.0 / s.bin_s)); };
  const int busy_bins = bins_of(cfg.busy_minutes), quiet_bins = bins_of(cfg.quiet_minutes);
  const std::vector<Candidate> busy = candidates(s.active, busy_bins), quiet = candidates(s.active, quiet_bins);
  const auto more = [](const Candidate& a, const Candidate& b) { return a.load > b.load; };
  const auto less = [](const Candidate& a, const Candidate& b) { return a.load < b.load; };
  const auto any = [](const Candidate&) { return true; };
  std::vector<StudyWindow> chosen, busy_w, quiet_w;
  for (int r = 1; r <= cfg.busy_count; ++r) {
    const Candidate* c = pick(busy, busy_bins, chosen, any, more);
    if (c == nullptr) break;
    const std::string rule = "the " + std::to_string(cfg.busy_minutes) + " min with the most aircraft active" +
                             (r > 1 ? " not overlapping the busier" : "");
    chosen.push_back(make_window(s, WindowKind::Busy, r, *c, busy_bins, rule));
    busy_w.push_back(chosen.back());
  }
  const auto low = [&](const Candidate& c) { return c.peak < cfg.quiet_below && c.load > 0; };
  const auto has_traffic = [](const Candidate& c) { return c.load > 0; };
  for (int r = 1; r <= cfg.quiet_count; ++r) {
    std::string rule = "of the " + std::to_string(cfg.quiet_minutes) + " min windows with fewer than " +
                       std::to_string(cfg.quiet_below) + " aircraft active in every minute, the one with the most traffic" +
                       (chosen.empty() ? "" : " not overlapping one chosen");
    const Candidate* c = pick(quiet, quiet_bins, chosen, low, more);
    if (c == nullptr) {
      c = pick(quiet, quiet_bins, chosen, has_traffic, less);
      rule = "no free " + std::to_string(cfg.quiet_minutes) + " min window stays under " +
             std::to_string(cfg.quiet_below) + " aircraft active: the least loaded one with traffic";
    }
    if (c == nullptr) break;
    chosen.push_back(make_window(s, WindowKind::Quiet, r, *c, quiet_bins, rule));
    quiet_w.push_back(chosen.back());
  }
  std::vector<StudyWindow> out;
  for (std::size_t i = 0; i < std::max(busy_w.size(), quiet_w.size()); ++i) {
    if (i < quiet_w.size()) out.push_back(quiet_w[i]);
    if (i < busy_w.size()) out.push_back(busy_w[i]);
  }
  return out;
}

} // namespace tma::refly
