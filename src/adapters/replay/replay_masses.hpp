#pragma once
/// @file replay_masses.hpp
/// @brief Mass estimates for recorded flights, which carry none (SPEC masses, the report's
/// assumptions): departures at MTOW, arrivals at MTOW less 80 % of the fuel capacity, of the
/// type's performance data or its surrogate's (SPEC "Unknown aircraft types").
#include <set>
#include <string>

#include "adapters/performance/performance_catalog.hpp"
#include "core/aircraft_state.hpp"

namespace tma::replay {

class ReplayMasses {
 public:
  /// Empty folder: the built-in A320 for every type. Throws what PerformanceCatalog throws.
  explicit ReplayMasses(const std::string& openap_dir);

  double mass_kg(const std::string& icao_type, Role role);
  /// Types seen that have no data of their own.
  const std::set<std::string>& surrogate_types() const { return surrogates_; }

 private:
  performance::PerformanceCatalog catalog_;
  std::set<std::string> surrogates_;
};

} // namespace tma::replay
