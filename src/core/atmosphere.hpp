#pragma once
/// @file atmosphere.hpp
/// @brief ISA atmosphere as used by OpenAP (data README "OpenAP model, as formulas").
#include <cmath>

#include "constants.hpp"
#include "hd.hpp"

namespace tma {

/// ISA temperature (K) at geopotential height h (m); tropopause at 11 km.
TMA_HD inline real isa_temperature(real h_m) {
  const real t = kT0 - 0.0065f * h_m;
  return t > 216.65f ? t : 216.65f;
}

/// ISA density (kg/m^3).
TMA_HD inline real isa_density(real h_m) {
  const real t = isa_temperature(h_m);
  const real above_tropopause = h_m > 11000.0f ? h_m - 11000.0f : 0.0f;
  return kRho0 * std::pow(t / kT0, 4.256848f) * std::exp(-above_tropopause / 6341.552f);
}

/// ISA static pressure (Pa), p = rho R T.
TMA_HD inline real isa_pressure(real h_m) {
  return isa_density(h_m) * kRGas * isa_temperature(h_m);
}

/// Speed of sound (m/s).
TMA_HD inline real speed_of_sound(real h_m) {
  return std::sqrt(kGammaAir * kRGas * isa_temperature(h_m));
}

/// The ISA at one height, computed once per state: the drag, both thrust limits and the
/// airspeed conversion all read it (each transcendental call costs in the rollout loop).
struct Air {
  real temperature_k;
  real density;
  real pressure_pa;
  real sound_mps;
};

TMA_HD inline Air isa_air(real h_m) {
  Air a;
  a.temperature_k = isa_temperature(h_m);
  a.density = isa_density(h_m);
  a.pressure_pa = a.density * kRGas * a.temperature_k;
  a.sound_mps = std::sqrt(kGammaAir * kRGas * a.temperature_k);
  return a;
}

/// Calibrated airspeed from true airspeed (compressible flow, as OpenAP's aero.tas2cas).
TMA_HD inline real tas_to_cas(real tas_mps, const Air& air) {
  const real p = air.pressure_pa;
  const real qdyn = p * (std::pow(1.0f + air.density * tas_mps * tas_mps / (7.0f * p), 3.5f) - 1.0f);
  return std::sqrt(7.0f * kP0 / kRho0 * (std::pow(qdyn / kP0 + 1.0f, 1.0f / 3.5f) - 1.0f));
}

TMA_HD inline real tas_to_cas(real tas_mps, real h_m) { return tas_to_cas(tas_mps, isa_air(h_m)); }

/// True airspeed from calibrated airspeed: the inverse of tas_to_cas (impact pressure from
/// CAS at sea level, then TAS from that impact pressure at the local air), for flight
/// recorders that log CAS.
TMA_HD inline real cas_to_tas(real cas_mps, const Air& air) {
  const real qc = kP0 * (std::pow(1.0f + kRho0 * cas_mps * cas_mps / (7.0f * kP0), 3.5f) - 1.0f);
  const real p = air.pressure_pa;
  return std::sqrt(7.0f * p / air.density * (std::pow(qc / p + 1.0f, 1.0f / 3.5f) - 1.0f));
}

TMA_HD inline real cas_to_tas(real cas_mps, real h_m) { return cas_to_tas(cas_mps, isa_air(h_m)); }

} // namespace tma
