#include "sample_validation.hpp"

#include <cmath>
#include <sstream>

namespace tma::service {

const char* reject_reason_name(RejectReason r) {
  switch (r) {
    case RejectReason::NotFinite: return "not_finite";
    case RejectReason::OutOfRange: return "out_of_range";
    case RejectReason::TimeBackwards: return "time_backwards";
    case RejectReason::Stale: return "stale";
    case RejectReason::CallsignChanged: return "callsign_changed";
    case RejectReason::Malformed: return "malformed";
    case RejectReason::Future: return "future";
    case RejectReason::SourceLimit: return "source_limit";
    case RejectReason::OtherSource: return "other_source";
    case RejectReason::Implausible: return "implausible";
  }
  return "unknown";
}

namespace {

std::optional<Rejection> outside(const char* field, double v, double lo, double hi) {
  if (v >= lo && v <= hi) return std::nullopt;
  std::ostringstream s;
  s << field << " " << v << " outside [" << lo << ", " << hi << "]";
  return Rejection{RejectReason::OutOfRange, s.str()};
}

}  // namespace

std::optional<Rejection> check_sample_values(const dds::StateMessage& m, const SampleLimits& l) {
  if (m.id.empty()) return Rejection{RejectReason::Malformed, "empty id"};
  if (m.role_code != 0 && m.role_code != 1) {
    return Rejection{RejectReason::Malformed, "unknown role code " + std::to_string(m.role_code)};
  }
  const AircraftState& s = m.state;
  const struct { const char* name; double v; } values[] = {
      {"time_s", m.time_s}, {"x_m", s.x_m}, {"y_m", s.y_m}, {"z_m", s.z_m},
      {"tas_mps", s.tas_mps}, {"heading", s.chi_rad}, {"mass_kg", s.mass_kg}};
  for (const auto& f : values) {
    if (!std::isfinite(f.v)) return Rejection{RejectReason::NotFinite, std::string(f.name) + " is not finite"};
  }
  if (auto r = outside("x_m", s.x_m, -l.horizontal_m, l.horizontal_m)) return r;
  if (auto r = outside("y_m", s.y_m, -l.horizontal_m, l.horizontal_m)) return r;
  if (auto r = outside("z_m", s.z_m, l.z_min_m, l.z_max_m)) return r;
  if (auto r = outside("tas_mps", s.tas_mps, l.tas_min_mps, l.tas_max_mps)) return r;
  if (auto r = outside("mass_kg", s.mass_kg, l.mass_min_kg, l.mass_max_kg)) return r;
  // Departure intent: a NaN bearing means "not known" (the service uses the runway heading);
  // a non-finite target is bad data.
  if (m.role == Role::Departure) {
    if (!std::isfinite(m.intent.target_alt_m) || !std::isfinite(m.intent.target_tas_mps)) {
      return Rejection{RejectReason::NotFinite, "departure target is not finite"};
    }
    if (std::isinf(m.intent.desired_bearing_rad)) return Rejection{RejectReason::NotFinite, "exit bearing is infinite"};
    // The ranges a scenario file allows for the same targets.
    if (auto r = outside("target_altitude_m", m.intent.target_alt_m, 500.0, 15000.0)) return r;
    if (auto r = outside("target_tas_mps", m.intent.target_tas_mps, 60.0, 300.0)) return r;
  }
  return std::nullopt;
}

} // namespace tma::service
