#pragma once
/// @file aircraft_types.hpp
/// @brief ICAO types of the traffic picture to rows of the controller's performance table
/// (SPEC "Unknown aircraft types": a flagged surrogate, never a rejection). The controller
/// copies its table at start-up, so the table holds one row per type with data, fixed
/// before the first aircraft is seen; a surrogate points at the row of the type it borrows.
#include <map>
#include <string>
#include <vector>

#include "adapters/performance/performance_catalog.hpp"
#include "core/performance_params.hpp"

namespace tma::service {

struct TypeInfo {
  int perf_index = 0;      ///< into AircraftTypes::table()
  std::string model_type;  ///< whose performance is used
  bool surrogate = false;
  std::string reason;      ///< why a surrogate (the catalogue's rule)
  double cruise_mach = 0;  ///< of the model type (plausibility of speed); 0 unknown
};

class AircraftTypes {
 public:
  /// Empty folder: the built-in A320 only. Throws what PerformanceCatalog throws.
  explicit AircraftTypes(const std::string& openap_dir);

  /// Never throws; an unknown or malformed type gets a surrogate.
  TypeInfo resolve(const std::string& icao_type);

  const std::vector<PerformanceParams>& table() const { return table_; }

 private:
  performance::PerformanceCatalog catalog_;
  std::vector<PerformanceParams> table_;
  std::map<std::string, int> row_of_;  ///< model type -> row
};

} // namespace tma::service
