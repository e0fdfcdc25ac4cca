#pragma once
/// @file departure_energy.hpp
/// @brief The departure fuel term net of energy (DepartureFuelSettings::net_of_energy): fuel
/// that raises the aircraft's energy towards its targets is counted at what the energy is
/// worth, not as burnt.
///
/// Energy height e = z + v^2 / 2g (metres), with z capped at the target altitude and v at the
/// target speed: energy beyond the targets is worth nothing. At full thrust the aircraft
/// turns fuel into energy at (T_max - D) v / FF(T_max) watts per kg/s, so one metre of e costs
/// m g FF(T_max) / ((T_max - D) v) kg; the term takes the drag-free bound m g FF / (T_max v),
/// the least fuel a metre can cost, so the credit never exceeds the burn of a full-thrust
/// climb. Net burn = burn - credit over the horizon; SPEC E3's J = 1 - burn / F_max then
/// scores it (clipped to [0, 1]).
#include <cmath>

#include "../constants.hpp"
#include "../hd.hpp"

namespace tma {

TMA_HD inline real capped_energy_height_m(real z_m, real tas_mps, real target_alt_m, real target_tas_mps) {
  const real z = z_m < target_alt_m ? z_m : target_alt_m;
  const real v = tas_mps < target_tas_mps ? tas_mps : target_tas_mps;
  return z + v * v / (2.0f * 9.80665f);
}

/// Burn over the horizon less the energy credit; `end_energy_m` <= 0: no step flown.
TMA_HD inline real net_of_energy_burn_kg(real burn_kg, real start_energy_m, real end_energy_m,
                                         real fuel_per_energy_kg_per_m) {
  if (!(end_energy_m > 0.0f)) return burn_kg;
  return burn_kg - fuel_per_energy_kg_per_m * (end_energy_m - start_energy_m);
}

}  // namespace tma
