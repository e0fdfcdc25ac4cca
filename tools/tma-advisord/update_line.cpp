#include "update_line.hpp"

#include <spdlog/fmt/fmt.h>

namespace tma::advisord {

std::string update_line(const dds::StatusMessage& s) {
  const dds::RejectionCounts& r = s.rejected;
  const unsigned rejected = r.not_finite + r.out_of_range + r.time_backwards + r.stale + r.callsign_changed + r.malformed;
  return fmt::format("update {:5d}  active {:2d}  solve {:7.1f} ms (budget {:6.1f})  iter {:3d}{}  deadline {}  "
                     "conflicts {}  fallbacks {}  rejected {}",
                     s.update, s.active_aircraft, s.solve_ms, s.budget_ms, s.iterations, s.stopped_early ? "*" : " ",
                     s.deadline_met ? "met   " : "MISSED", s.predicted_conflicts, s.fallback_advisories, rejected);
}

} // namespace tma::advisord
