#include "update_line.hpp"

#include <spdlog/fmt/fmt.h>

namespace tma::advisord {

std::string update_line(const dds::StatusMessage& s) {
  const dds::RejectionCounts& r = s.rejected;
  const unsigned rejected = r.not_finite + r.out_of_range + r.time_backwards + r.stale + r.callsign_changed + r.malformed +
                            r.future + r.source_limit + r.other_source + r.implausible;
  std::string line = fmt::format("update {:5d}  active {:2d}  solve {:7.1f} ms (budget {:6.1f})  iter {:3d}{}  deadline {}  "
                                 "conflicts {}  fallbacks {}  rejected {}",
                                 s.update, s.active_aircraft, s.solve_ms, s.budget_ms, s.iterations,
                                 s.stopped_early ? "*" : " ", s.deadline_met ? "met   " : "MISSED", s.predicted_conflicts,
                                 s.fallback_advisories, rejected);
  // Only when there is something to say: the usual line stays as it was.
  if (s.held_over_capacity > 0) line += fmt::format("  held (over capacity) {}", s.held_over_capacity);
  if (s.unadvised_aircraft > 0) line += fmt::format("  unadvised (source over limit, on probation or unconfirmed) {}", s.unadvised_aircraft);
  if (s.coasting_aircraft > 0) line += fmt::format("  coasting {}", s.coasting_aircraft);
  if (s.sources_over_limit > 0) line += fmt::format("  sources over limit {}", s.sources_over_limit);
  if (s.dds_rejected_samples > 0 || s.dds_lost_samples > 0) {
    line += fmt::format("  dds refused {} lost {}", s.dds_rejected_samples, s.dds_lost_samples);
  }
  return line;
}

} // namespace tma::advisord
