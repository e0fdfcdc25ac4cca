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
  s.fallback_advisories(to_u16(m.fallback_advisories));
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
  m.fallback_advisories = s.fallback_advisories();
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
  return m;
}

} // namespace tma::dds
