#include "live_book.hpp"

#include <cmath>

#include "adapters/display/conflict_pairs.hpp"

namespace tma::display {

namespace {

/// States within half a second of the picture time are of it (sources stamp whole steps).
constexpr double kSameTimeS = 0.5;

const char* plan_source_name(dds::PlanSource p) {
  switch (p) {
    case dds::PlanSource::Solved: return "solved";
    case dds::PlanSource::Shifted: return "shifted";
    case dds::PlanSource::Hold: return "hold";
  }
  return "?";
}

}  // namespace

Advice advice_of(const dds::AdvisoryMessage& a) {
  Advice v;
  v.update = a.update;
  v.heading_deg = a.terms.heading_deg;
  v.altitude_ft = a.terms.altitude_ft;
  v.speed_kt = a.terms.speed_kt;
  v.vertical_rate_fpm = a.terms.vertical_rate_fpm;
  v.flags = {a.flags.fallback,       a.flags.surrogate_type,     a.flags.no_feasible_plan,
             a.flags.input_rejected, a.flags.predicted_conflict, a.flags.coasted};
  v.plan_source = plan_source_name(a.plan_source);
  v.performance_type = a.performance_type;
  v.iterations = a.iterations;
  v.costs = a.costs;
  for (const dds::PlanStepMessage& p : a.trajectory) v.plan.push_back({p.time_s, p.control, p.state});
  v.landing.number = a.landing.number;
  v.landing.runway = a.landing.runway;
  v.landing.delay_s = a.landing.delay_s;
  v.landing.wake_category = a.landing.wake_category;
  v.landing.priority = sequence_priority_name(a.landing.priority);
  return v;
}

DisplayStatus status_of(const dds::StatusMessage& s) {
  DisplayStatus d;
  d.update = s.update;
  d.solve_ms = s.solve_ms;
  d.budget_ms = s.budget_ms;
  d.deadline_met = s.deadline_met;
  d.fallback_advisories = s.fallback_advisories;
  d.infeasible_aircraft = s.infeasible_aircraft;
  d.predicted_conflicts = s.predicted_conflicts;
  d.active_aircraft = s.active_aircraft;
  d.backend = s.backend;
  const dds::RejectionCounts& r = s.rejected;
  const std::pair<const char*, std::uint32_t> reasons[] = {
      {"not_finite", r.not_finite},         {"out_of_range", r.out_of_range}, {"time_backwards", r.time_backwards},
      {"stale", r.stale},                   {"callsign_changed", r.callsign_changed}, {"malformed", r.malformed},
      {"future", r.future},                 {"source_limit", r.source_limit}, {"other_source", r.other_source},
      {"implausible", r.implausible}};
  for (const auto& [reason, count] : reasons) {
    if (count > 0) d.rejected.push_back({reason, count});
  }
  return d;
}

LiveBook::LiveBook(SeparationMinima minima, Clock::duration forget_after, int horizon_steps, double step_s)
    : minima_(minima), forget_after_(forget_after), horizon_steps_(horizon_steps), step_s_(step_s) {}

void LiveBook::on_state(dds::StateMessage&& s, Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (status_framed_ && s.time_s <= last_picture_s_ + kSameTimeS) late_ = true;
  Tracked& t = tracks_[s.id];
  t.states.push_back(std::move(s));
  while (t.states.size() > kStatesKept) t.states.pop_front();
  t.received = now;
  t.disposed = false;  // an id that comes back is a new flight
  states_changed_ = true;
}

void LiveBook::on_state_disposed(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = tracks_.find(id);
  if (it != tracks_.end()) it->second.disposed = true;
  advisories_.erase(id);
  states_changed_ = true;
}

void LiveBook::on_advisory(dds::AdvisoryMessage&& a) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string id = a.id;
  if (status_framed_ && a.update <= last_update_) late_ = true;
  advisories_[id] = std::move(a);
}

void LiveBook::on_advisory_disposed(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  advisories_.erase(id);
}

void LiveBook::on_status(dds::StatusMessage&& s) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_status_ = std::move(s);
}

bool LiveBook::status_pending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pending_status_.has_value();
}

bool LiveBook::states_changed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return states_changed_;
}

bool LiveBook::late_arrival() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return late_;
}

DisplayAircraft LiveBook::aircraft_view(const Tracked& t, std::size_t index) const {
  const dds::StateMessage& s = t.states[index];
  DisplayAircraft a;
  a.id = s.id;
  a.callsign = s.callsign;
  a.type = s.icao_type;
  a.role = s.role;
  a.state = s.state;
  a.vertical_rate_mps = s.vertical_rate_mps;
  a.ground_speed_mps = s.state.tas_mps;  // until a second position gives the ground speed
  if (index > 0 && s.time_s > t.states[index - 1].time_s) {
    const dds::StateMessage& b = t.states[index - 1];
    a.ground_speed_mps = std::hypot(s.state.x_m - b.state.x_m, s.state.y_m - b.state.y_m) / (s.time_s - b.time_s);
  }
  const auto adv = advisories_.find(s.id);
  if (adv != advisories_.end()) {
    a.advice = advice_of(adv->second);
    a.infeasible_plan = adv->second.flags.no_feasible_plan;
    for (const dds::PlanStepMessage& p : adv->second.trajectory) {
      a.predicted.push_back({p.time_s, p.state.x_m, p.state.y_m, p.state.z_m});
    }
  } else {
    a.predicted = dead_reckon(s.state, s.vertical_rate_mps, s.time_s, step_s_, horizon_steps_);
    a.dead_reckoned = true;
  }
  return a;
}

DisplayFrame LiveBook::frame(Clock::time_point now) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    if (now - it->second.received > forget_after_) {
      advisories_.erase(it->first);
      it = tracks_.erase(it);
    } else {
      ++it;
    }
  }
  const bool with_status = pending_status_.has_value();
  const double picture_s = with_status ? pending_status_->picture_time_s : 0.0;
  DisplayFrame f;
  for (const auto& [id, t] : tracks_) {
    if (!with_status) {
      if (t.disposed) continue;
      f.aircraft.push_back(aircraft_view(t, t.states.size() - 1));
      f.time_s = std::max(f.time_s, t.states.back().time_s);
      continue;
    }
    // The latest state of the picture's time or before; none: it came after the picture.
    std::size_t k = t.states.size();
    while (k > 0 && t.states[k - 1].time_s > picture_s + kSameTimeS) --k;
    if (k == 0) continue;
    if (t.disposed && t.states.back().time_s < picture_s - kSameTimeS) continue;  // gone before it
    f.aircraft.push_back(aircraft_view(t, k - 1));
  }
  // Disposed aircraft leave once shown at their last time (or when no status says when).
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    const bool shown = !with_status || it->second.states.back().time_s <= picture_s + kSameTimeS;
    it = it->second.disposed && shown ? tracks_.erase(it) : std::next(it);
  }
  f.update = last_update_;
  if (pending_status_) {
    ++updates_seen_;
    if (pending_status_->deadline_met) ++deadlines_met_;
    DisplayStatus st = status_of(*pending_status_);
    st.updates_seen = updates_seen_;
    st.deadlines_met = deadlines_met_;
    f.update = last_update_ = pending_status_->update;
    status_framed_ = true;
    last_picture_s_ = picture_s;
    f.time_s = picture_s;
    f.status = st;
    pending_status_.reset();
  }
  f.conflicts = find_conflicts(f.aircraft, minima_);
  states_changed_ = false;
  late_ = false;
  return f;
}

} // namespace tma::display
