#include "source_book.hpp"

#include <algorithm>
#include <sstream>

namespace tma::service {

SourceBook::SourceBook(SourceLimits limits, double rate) : limits_(limits), rate_(rate) {}

SourceBook::Source& SourceBook::source(const std::string& id, Time at) {
  auto [it, added] = sources_.try_emplace(id);
  if (added) {
    it->second.stats.source = id;
    it->second.tokens = limits_.max_aircraft;  // the burst: a source's whole picture at once
    it->second.refilled_at = at;
    it->second.last_heard = at;
  }
  return it->second;
}

std::optional<std::string> SourceBook::admit_new_id(const std::string& id, Time at, bool* newly_over) {
  *newly_over = false;
  if (!knows(id) && sources_.size() >= limits_.max_sources) {
    return "more than " + std::to_string(limits_.max_sources) + " sources";
  }
  Source& s = source(id, at);
  const double wall_s = std::chrono::duration<double>(at - s.refilled_at).count();
  s.tokens = std::min<double>(limits_.max_aircraft, s.tokens + wall_s * rate_ * limits_.new_ids_per_s);
  s.refilled_at = at;
  std::string why;
  if (s.stats.aircraft >= limits_.max_aircraft) {
    why = "the source holds " + std::to_string(s.stats.aircraft) + " aircraft, the limit is " +
          std::to_string(limits_.max_aircraft);
  } else if (s.tokens < 1.0) {
    std::ostringstream o;
    o << "the source brings new ids faster than " << limits_.new_ids_per_s << " per second";
    why = o.str();
  } else if (s.stats.over_limit) {
    why = "the source went over a limit before";
  }
  if (!why.empty()) {
    *newly_over = !s.stats.over_limit;
    s.stats.over_limit = true;
    return why;
  }
  s.tokens -= 1.0;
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

void SourceBook::rejected(const std::string& id, Time at, bool for_limit, bool future) {
  if (!knows(id) && sources_.size() >= limits_.max_sources) return;  // counted in the totals only
  Source& src = source(id, at);
  src.last_heard = at;
  SourceStats& s = src.stats;
  ++s.rejected;
  if (for_limit) ++s.over_limit_rejected;
  if (future) ++s.future;
}

bool SourceBook::over_limit(const std::string& id) const {
  const auto it = sources_.find(id);
  return it != sources_.end() && it->second.stats.over_limit;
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

std::uint32_t SourceBook::over_limit_sources() const {
  return static_cast<std::uint32_t>(
      std::count_if(sources_.begin(), sources_.end(), [](const auto& p) { return p.second.stats.over_limit; }));
}

}  // namespace tma::service
