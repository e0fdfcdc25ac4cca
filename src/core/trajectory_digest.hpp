#pragma once
/// @file trajectory_digest.hpp
/// @brief A 64-bit FNV-1a digest of a run's trajectory log (step, id, state and control
/// bits), so two runs can be shown bit-identical without shipping their logs: tma-plant
/// prints it, and the lockstep test compares it with an in-process tma-sim run.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "plant_result.hpp"

namespace tma {

inline std::uint64_t trajectory_digest(const std::vector<TrajectoryRow>& rows) {
  std::uint64_t h = 14695981039346656037ull;
  auto mix = [&h](const void* p, std::size_t n) {
    const unsigned char* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= b[i];
      h *= 1099511628211ull;
    }
  };
  for (const TrajectoryRow& r : rows) {
    mix(&r.step, sizeof r.step);
    mix(r.id.data(), r.id.size());
    // Field by field: the structs have no padding today, but a digest must not depend on it.
    const real s[] = {r.state.x_m, r.state.y_m, r.state.z_m, r.state.tas_mps, r.state.chi_rad, r.state.mass_kg};
    const real c[] = {r.control.throttle, r.control.bank_rad, r.control.climb_rad};
    mix(s, sizeof s);
    mix(c, sizeof c);
  }
  return h;
}

/// The digest as tma-plant prints it: 16 lower-case hex digits.
inline std::string trajectory_digest_hex(const std::vector<TrajectoryRow>& rows) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(trajectory_digest(rows)));
  return hex;
}

} // namespace tma
