#include "status_conversion.hpp"

#include <algorithm>
#include <cstdint>

#include "bounds_check.hpp"

namespace tma::dds {

namespace {

std::uint16_t to_u16(int v) { return static_cast<std::uint16_t>(std::clamp(v, 0, 65535)); }

}  // namespace

std::string check_bounds(const StatusMessage& m) {
  std::string why;
  check_chars(why, "service", m.service, IdlBounds::id_chars);
  check_chars(why, "backend", m.backend, IdlBounds::backend_chars);
  if (m.source_status.size() > IdlBounds::status_sources) why += "source_status holds more than 16 sources; ";
  for (const SourceStatusMessage& src : m.source_status) check_chars(why, "source", src.source, IdlBounds::source_chars);
  return why;
}

tma_idl::ServiceStatus to_idl(const StatusMessage& m) {
  tma_idl::ServiceStatus s;
  s.service(m.service);
  s.update(m.update);
  s.picture_time_s(m.picture_time_s);
  s.solve_ms(m.solve_ms);
  s.budget_ms(m.budget_ms);
  s.iterations(to_u16(m.iterations));
  s.deadline_met(m.deadline_met);
  s.stopped_early(m.stopped_early);
  s.backend(m.backend);
  s.active_aircraft(to_u16(m.active_aircraft));
  s.advisories(to_u16(m.advisories));
  s.solved_advisories(to_u16(m.solved_advisories));
  s.fallback_advisories(to_u16(m.fallback_advisories));
  s.held_over_capacity(to_u16(m.held_over_capacity));
  s.unadvised_aircraft(to_u16(m.unadvised_aircraft));
  s.coasting_aircraft(to_u16(m.coasting_aircraft));
  s.infeasible_aircraft(to_u16(m.infeasible_aircraft));
  s.predicted_conflicts(to_u16(m.predicted_conflicts));
  s.surrogate_aircraft(to_u16(m.surrogate_aircraft));
  s.missed_ticks(m.missed_ticks);
  s.rejected().not_finite(m.rejected.not_finite);
  s.rejected().out_of_range(m.rejected.out_of_range);
  s.rejected().time_backwards(m.rejected.time_backwards);
  s.rejected().stale(m.rejected.stale);
  s.rejected().callsign_changed(m.rejected.callsign_changed);
  s.rejected().malformed(m.rejected.malformed);
  s.rejected().future(m.rejected.future);
  s.rejected().source_limit(m.rejected.source_limit);
  s.rejected().other_source(m.rejected.other_source);
  s.rejected().implausible(m.rejected.implausible);
  s.dds_rejected_samples(m.dds_rejected_samples);
  s.dds_lost_samples(m.dds_lost_samples);
  s.incompatible_state_writers(m.incompatible_state_writers);
  s.lenient_state_writers(m.lenient_state_writers);
  s.update_interval_s(m.update_interval_s);
  s.clock_rate(m.clock_rate);
  s.sources(to_u16(m.sources));
  s.sources_over_limit(to_u16(m.sources_over_limit));
  for (const SourceStatusMessage& src : m.source_status) {
    tma_idl::SourceStatus o;
    o.source(src.source);
    o.aircraft(src.aircraft);
    o.accepted(src.accepted);
    o.rejected(src.rejected);
    o.over_limit_rejected(src.over_limit_rejected);
    o.future(src.future);
    o.over_limit(src.over_limit);
    o.on_probation(src.on_probation);
    s.source_status().push_back(o);
  }
  return s;
}

StatusMessage from_idl(const tma_idl::ServiceStatus& s) {
  StatusMessage m;
  m.service = s.service().to_string();
  m.update = s.update();
  m.picture_time_s = s.picture_time_s();
  m.solve_ms = s.solve_ms();
  m.budget_ms = s.budget_ms();
  m.iterations = s.iterations();
  m.deadline_met = s.deadline_met();
  m.stopped_early = s.stopped_early();
  m.backend = s.backend().to_string();
  m.active_aircraft = s.active_aircraft();
  m.advisories = s.advisories();
  m.solved_advisories = s.solved_advisories();
  m.fallback_advisories = s.fallback_advisories();
  m.held_over_capacity = s.held_over_capacity();
  m.unadvised_aircraft = s.unadvised_aircraft();
  m.coasting_aircraft = s.coasting_aircraft();
  m.infeasible_aircraft = s.infeasible_aircraft();
  m.predicted_conflicts = s.predicted_conflicts();
  m.surrogate_aircraft = s.surrogate_aircraft();
  m.missed_ticks = s.missed_ticks();
  m.rejected.not_finite = s.rejected().not_finite();
  m.rejected.out_of_range = s.rejected().out_of_range();
  m.rejected.time_backwards = s.rejected().time_backwards();
  m.rejected.stale = s.rejected().stale();
  m.rejected.callsign_changed = s.rejected().callsign_changed();
  m.rejected.malformed = s.rejected().malformed();
  m.rejected.future = s.rejected().future();
  m.rejected.source_limit = s.rejected().source_limit();
  m.rejected.other_source = s.rejected().other_source();
  m.rejected.implausible = s.rejected().implausible();
  m.dds_rejected_samples = s.dds_rejected_samples();
  m.dds_lost_samples = s.dds_lost_samples();
  m.incompatible_state_writers = s.incompatible_state_writers();
  m.lenient_state_writers = s.lenient_state_writers();
  m.update_interval_s = s.update_interval_s();
  m.clock_rate = s.clock_rate();
  m.sources = s.sources();
  m.sources_over_limit = s.sources_over_limit();
  for (const tma_idl::SourceStatus& o : s.source_status()) {
    SourceStatusMessage src;
    src.source = o.source().to_string();
    src.aircraft = o.aircraft();
    src.accepted = o.accepted();
    src.rejected = o.rejected();
    src.over_limit_rejected = o.over_limit_rejected();
    src.future = o.future();
    src.over_limit = o.over_limit();
    src.on_probation = o.on_probation();
    m.source_status.push_back(src);
  }
  return m;
}

} // namespace tma::dds
