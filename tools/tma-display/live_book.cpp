#include "live_book.hpp"

#include <cmath>

#include "adapters/display/conflict_pairs.hpp"

namespace tma::display {

namespace {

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
  auto it = tracks_.find(s.id);
  if (it == tracks_.end()) {
    const std::string id = s.id;
    tracks_.emplace(id, Tracked{std::move(s), std::nullopt, now});
  } else {
    it->second.before = std::move(it->second.last);
    it->second.last = std::move(s);
    it->second.received = now;
  }
  states_changed_ = true;
}

void LiveBook::on_state_disposed(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  tracks_.erase(id);
  advisories_.erase(id);
  states_changed_ = true;
}

void LiveBook::on_advisory(dds::AdvisoryMessage&& a) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string id = a.id;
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

DisplayAircraft LiveBook::aircraft_view(const Tracked& t) const {
  const dds::StateMessage& s = t.last;
  DisplayAircraft a;
  a.id = s.id;
  a.callsign = s.callsign;
  a.type = s.icao_type;
  a.role = s.role;
  a.state = s.state;
  a.vertical_rate_mps = s.vertical_rate_mps;
  a.ground_speed_mps = s.state.tas_mps;  // until a second position gives the ground speed
  if (t.before && s.time_s > t.before->time_s) {
    a.ground_speed_mps = std::hypot(s.state.x_m - t.before->state.x_m, s.state.y_m - t.before->state.y_m) /
                         (s.time_s - t.before->time_s);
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
  DisplayFrame f;
  for (const auto& [id, t] : tracks_) {
    f.aircraft.push_back(aircraft_view(t));
    f.time_s = std::max(f.time_s, t.last.time_s);
  }
  f.update = last_update_;
  if (pending_status_) {
    ++updates_seen_;
    if (pending_status_->deadline_met) ++deadlines_met_;
    DisplayStatus st = status_of(*pending_status_);
    st.updates_seen = updates_seen_;
    st.deadlines_met = deadlines_met_;
    f.update = last_update_ = pending_status_->update;
    f.time_s = pending_status_->picture_time_s;
    f.status = st;
    pending_status_.reset();
  }
  f.conflicts = find_conflicts(f.aircraft, minima_);
  states_changed_ = false;
  return f;
}

} // namespace tma::display
