#include "aircraft_types.hpp"

namespace tma::service {

AircraftTypes::AircraftTypes(const std::string& openap_dir) : catalog_(openap_dir) {
  for (const std::string& t : catalog_.types_with_data()) {
    row_of_[t] = static_cast<int>(table_.size());
    table_.push_back(*catalog_.find(t));
  }
}

TypeInfo AircraftTypes::resolve(const std::string& icao_type) {
  const performance::TypeResolution r = catalog_.resolve(icao_type);
  TypeInfo info;
  info.model_type = r.model_type;
  info.surrogate = r.surrogate;
  info.reason = r.reason;
  // A resolution always names a type with data, so its row exists; the A320 (always
  // present) is the last resort should the catalogue ever say otherwise.
  const auto it = row_of_.find(r.model_type);
  info.perf_index = it != row_of_.end() ? it->second : row_of_.at("A320");
  info.cruise_mach = table_[static_cast<std::size_t>(info.perf_index)].cruise_mach;
  return info;
}

} // namespace tma::service
