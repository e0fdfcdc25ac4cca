#include "source_book.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tma::service {

SourceBook::SourceBook(SourceLimits limits, double rate) : limits_(limits), rate_(rate) {}

double SourceBook::tokens_at(const Source& s, Time at) const {
  const double wall_s = std::chrono::duration<double>(at - s.refilled_at).count();
  // Joining: its whole picture at once; after: bursts of burst_ids (what is left of the
  // join allowance is cut to that).
  const bool joining = at - s.first_heard < probation();
  const double cap = joining ? limits_.max_aircraft : std::min(limits_.max_aircraft, limits_.burst_ids);
  return std::min(s.tokens + wall_s * rate_ * limits_.new_ids_per_s, cap);
}

double SourceBook::recent_new_ids_at(const Source& s, Time at) const {
  const double tau_s = std::chrono::duration<double>(probation()).count();
  if (s.recent_new_ids == 0.0 || tau_s <= 0.0) return 0.0;
  return s.recent_new_ids * std::exp(-std::chrono::duration<double>(at - s.recent_at).count() / tau_s);
}

std::chrono::nanoseconds SourceBook::probation() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(limits_.probation_s / rate_));
}

SourceBook::Source& SourceBook::source(const std::string& id, Time at) {
  const bool others_hold_aircraft =
      std::any_of(sources_.begin(), sources_.end(), [](const auto& p) { return p.second.stats.aircraft > 0; });
  auto [it, added] = sources_.try_emplace(id);
  if (added) {
    if (!first_heard_) first_heard_ = at;
    it->second.trusted_at_join = at - *first_heard_ <= probation() / 10 || !others_hold_aircraft;
    it->second.stats.source = id;
    it->second.tokens = limits_.max_aircraft;  // the burst: a source's whole picture at once
    it->second.refilled_at = at;
    it->second.last_heard = at;
    it->second.first_heard = at;
  }
  return it->second;
}

std::string SourceBook::rate_reason() const {
  std::ostringstream o;
  o << "the source brings new ids faster than " << limits_.new_ids_per_s << " per second";
  return o.str();
}

void SourceBook::count_new_id(Source& s, Time at, bool toward_probation) {
  s.tokens = tokens_at(s, at) - 1.0;
  s.refilled_at = at;
  if (!toward_probation) return;
  s.recent_new_ids = recent_new_ids_at(s, at) + 1.0;
  s.recent_at = at;
}

std::optional<std::string> SourceBook::admit_new_id(const std::string& id, Time at, bool* newly_over) {
  *newly_over = false;
  if (!knows(id) && sources_.size() >= limits_.max_sources) {
    return "more than " + std::to_string(limits_.max_sources) + " sources";
  }
  Source& s = source(id, at);
  std::string why;
  if (s.stats.aircraft >= limits_.max_aircraft) {
    why = "the source holds " + std::to_string(s.stats.aircraft) + " aircraft, the limit is " +
          std::to_string(limits_.max_aircraft);
  } else if (tokens_at(s, at) < 1.0) {
    why = rate_reason();
  } else if (s.stats.over_limit) {
    why = "the source went over a limit before";
  }
  if (!why.empty()) {
    *newly_over = !s.stats.over_limit;
    s.stats.over_limit = true;
    return why;
  }
  // A source heard at start-up brings its picture at once: only its later ids count for
  // probation (the tokens count them all).
  count_new_id(s, at, !heard_at_startup(s) || at - s.first_heard >= probation());
  return std::nullopt;
}

void SourceBook::held(const std::string& id, int delta) {
  const auto it = sources_.find(id);
  if (it == sources_.end()) return;
  std::uint32_t& n = it->second.stats.aircraft;
  n = delta < 0 ? n - std::min<std::uint32_t>(n, static_cast<std::uint32_t>(-delta)) : n + static_cast<std::uint32_t>(delta);
}

void SourceBook::accepted(const std::string& id, Time at) {
  Source& s = source(id, at);
  ++s.stats.accepted;
  s.last_heard = at;
}

std::optional<std::string> SourceBook::rejected(const std::string& id, Time at, bool for_limit, bool future,
                                                bool new_id_off_clock) {
  if (!knows(id) && sources_.size() >= limits_.max_sources) return std::nullopt;  // counted in the totals only
  Source& src = source(id, at);
  src.last_heard = at;
  std::optional<std::string> newly_over;
  // A new id rejected as stale or future counts as a new id, for probation and for the
  // rate: a flood whose samples arrive late brings few accepted ids, and must not look like
  // a quiet feed (its trust decays while the service is not hearing it, and it came back
  // trusted after a stall of the reader) nor keep its tokens.
  if (new_id_off_clock) {
    count_new_id(src, at, true);
    if (src.tokens < 0.0) {
      src.tokens = 0.0;
      if (!src.stats.over_limit) newly_over = rate_reason() + " (counting those behind or ahead of the service's clock)";
      src.stats.over_limit = true;
    }
  }
  SourceStats& s = src.stats;
  ++s.rejected;
  if (for_limit) ++s.over_limit_rejected;
  if (future) ++s.future;
  return newly_over;
}

bool SourceBook::over_limit(const std::string& id) const {
  const auto it = sources_.find(id);
  return it != sources_.end() && it->second.stats.over_limit;
}

bool SourceBook::on_probation(const std::string& id, Time now) const {
  const auto it = sources_.find(id);
  if (it == sources_.end()) return true;
  const Source& s = it->second;
  if (now - s.first_heard < probation() && !heard_at_startup(s)) return true;
  return recent_new_ids_at(s, now) > 0.5 * std::min(limits_.max_aircraft, limits_.burst_ids);
}

bool SourceBook::silent_for(const std::string& id, Time now, std::chrono::nanoseconds d) const {
  const auto it = sources_.find(id);
  return it == sources_.end() || now - it->second.last_heard > d;
}

void SourceBook::forget_silent(Time now, std::chrono::nanoseconds older_than) {
  for (auto it = sources_.begin(); it != sources_.end();) {
    if (it->second.stats.aircraft == 0 && now - it->second.last_heard > older_than) it = sources_.erase(it);
    else ++it;
  }
}

std::vector<SourceStats> SourceBook::stats() const {
  std::vector<SourceStats> v;
  v.reserve(sources_.size());
  for (const auto& [id, s] : sources_) v.push_back(s.stats);
  return v;
}

std::vector<SourceStats> SourceBook::stats(Time now) const {
  std::vector<SourceStats> v = stats();
  for (SourceStats& s : v) s.on_probation = on_probation(s.source, now);
  return v;
}

std::uint32_t SourceBook::over_limit_sources() const {
  return static_cast<std::uint32_t>(
      std::count_if(sources_.begin(), sources_.end(), [](const auto& p) { return p.second.stats.over_limit; }));
}

}  // namespace tma::service
