#include "source_clock.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace tma::service {

namespace {

/// Median of [first, last) (reorders it; the mean of the two middle values of an even count).
double median(double* first, double* last) {
  const std::ptrdiff_t n = last - first;
  double* mid = first + n / 2;
  std::nth_element(first, mid, last);
  if (n % 2 == 1) return *mid;
  return 0.5 * (*std::max_element(first, mid) + *mid);
}

double median(std::vector<double> v) { return median(v.data(), v.data() + v.size()); }

}  // namespace

SourceClock::SourceClock(Settings s) : settings_(s), epoch_(std::chrono::steady_clock::now()) {}

double SourceClock::scaled_s(Time at) const {
  return settings_.rate * std::chrono::duration<double>(at - epoch_).count();
}

bool SourceClock::live(const Source& s, Time now) const { return now - s.last_heard <= settings_.live_for; }

SourceClock::Verdict SourceClock::observe(const std::string& source, double time_s, Time at, bool trusted) {
  if (frame_time_s_) {
    if (time_s > *frame_time_s_ + settings_.future_after_s) return Verdict::Future;
    if (time_s < *frame_time_s_ - settings_.stale_after_s) return Verdict::Stale;
    return Verdict::Ok;
  }
  const double scaled = scaled_s(at);
  auto [it, added] = sources_.try_emplace(source);
  Source& s = it->second;
  if (added) s.first_heard = next_order_++;
  // The source is live now with what it said before: the reference is brought up to date
  // (sources gone silent lose their say), then the sample is judged, and only then learnt
  // from: a sample never votes on its own verdict.
  if (!added) {
    s.last_heard = at;
    s.trusted = trusted;
    update_reference(at);
  }
  Verdict v = Verdict::Ok;
  if (reference_offset_s_) {
    const double ahead_s = time_s - (scaled + *reference_offset_s_);
    if (ahead_s > settings_.future_after_s) v = Verdict::Future;
    else if (ahead_s < -settings_.stale_after_s) v = Verdict::Stale;
  }
  s.offsets_s.push_back(time_s - scaled);
  if (s.offsets_s.size() > kOffsetWindow) s.offsets_s.pop_front();
  // On the stack: this runs for every sample, a flood's included.
  std::array<double, kOffsetWindow> window{};
  std::copy(s.offsets_s.begin(), s.offsets_s.end(), window.begin());
  s.offset_s = median(window.data(), window.data() + s.offsets_s.size());
  s.last_heard = at;
  s.trusted = trusted;
  update_reference(at);
  return v;
}

void SourceClock::update_reference(Time now) {
  const double tol = settings_.future_after_s;
  std::vector<const Source*> voters;
  for (const auto& [id, s] : sources_) {
    if (s.trusted && live(s, now)) voters.push_back(&s);
  }
  if (voters.empty()) return;  // keep what the reference was (or none)
  if (reference_offset_s_) {
    std::vector<double> agreeing;
    for (const Source* s : voters) {
      if (std::abs(s->offset_s - *reference_offset_s_) <= tol) agreeing.push_back(s->offset_s);
    }
    if (!agreeing.empty()) {
      reference_offset_s_ = median(std::move(agreeing));
      return;
    }
  }
  // No live source agrees with the reference (or there is none yet): the largest group of
  // live trusted sources that agree with each other sets it; ties to the earliest heard.
  const Source* best = nullptr;
  std::size_t best_size = 0;
  for (const Source* s : voters) {
    std::size_t size = 0;
    for (const Source* o : voters) size += std::abs(o->offset_s - s->offset_s) <= tol ? 1 : 0;
    if (size > best_size || (size == best_size && s->first_heard < best->first_heard)) {
      best = s;
      best_size = size;
    }
  }
  std::vector<double> group;
  for (const Source* o : voters) {
    if (std::abs(o->offset_s - best->offset_s) <= tol) group.push_back(o->offset_s);
  }
  reference_offset_s_ = median(std::move(group));
}

void SourceClock::set_frame_time(double time_s) { frame_time_s_ = time_s; }

std::optional<double> SourceClock::now_s(Time at) const {
  if (frame_time_s_) return frame_time_s_;
  if (!reference_offset_s_) return std::nullopt;
  return scaled_s(at) + *reference_offset_s_;
}

void SourceClock::forget_silent(Time now, std::chrono::nanoseconds older_than) {
  for (auto it = sources_.begin(); it != sources_.end();) {
    if (now - it->second.last_heard > older_than) it = sources_.erase(it);
    else ++it;
  }
}

}  // namespace tma::service
