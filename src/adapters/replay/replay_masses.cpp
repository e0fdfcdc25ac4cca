#include "replay_masses.hpp"

#include "core/entry_states.hpp"

namespace tma::replay {

ReplayMasses::ReplayMasses(const std::string& openap_dir) : catalog_(openap_dir) {}

double ReplayMasses::mass_kg(const std::string& icao_type, Role role) {
  const performance::TypeResolution r = catalog_.resolve(icao_type);
  if (r.surrogate) surrogates_.insert(icao_type);
  const PerformanceParams& p = catalog_.table().at(static_cast<std::size_t>(r.index));
  return role == Role::Departure ? p.mtow_kg : arrival_mass_kg(p);
}

} // namespace tma::replay
