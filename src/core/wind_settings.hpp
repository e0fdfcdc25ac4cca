#pragma once
/// @file wind_settings.hpp
/// @brief Settings of the wind model, host side, with their defaults (report section "Wind
/// Model", SPEC E9 and the defaults table). Every field is a config setting (`wind:` in
/// YAML, the same names). A WindField turns them into the model a rollout reads.
#include <vector>

#include "wind_model.hpp"

namespace tma {

/// One entry of the sigma(z) table: standard deviation of each wind-error component.
struct SigmaPoint {
  real altitude_m;
  real sigma_mps;
};

/// Nominal wind of one altitude layer.
struct WindLayer {
  real altitude_m;
  real u_mps;
  real v_mps;
};

/// One forecast at a time (seconds since the start of the run).
struct WindForecast {
  real time_s;
  real u_mps;
  real v_mps;
};

struct NominalWindSettings {
  NominalKind kind = NominalKind::Constant;
  real u_mps = 0;  ///< Constant; the report's scenarios used no prevailing wind
  real v_mps = 0;
  std::vector<WindLayer> layers;        ///< Layers: increasing altitude
  std::vector<WindForecast> forecasts;  ///< TimeSeries: increasing time
};

/// Report eq. cov: rho = sigma(z) sigma(z') exp(-lambda |t - t'|) exp(-beta |horizontal
/// distance|) exp(-gamma |z - z'|).
struct WindCorrelationSettings {
  /// sigma(z), linear between entries, held beyond them (SPEC defaults table).
  std::vector<SigmaPoint> sigma_by_altitude{{0.0f, 2.0f}, {5000.0f, 3.0f}, {10000.0f, 4.0f}};
  real beta_per_m = 1.6e-6f;    ///< horizontal decay (report, Lygeros and Glover)
  real gamma_per_m = 1.5e-5f;   ///< vertical decay (report)
  real lambda_per_s = 6e-6f;    ///< temporal decay; the report's m^-1 is s^-1 (SPEC E9)
  /// G_t of a = exp(-dt / G_t); 0 means 1 / lambda, which makes the AR(1) model reproduce
  /// the exp(-lambda |t - t'|) factor of eq. cov exactly.
  real time_scale_s = 0;
};

/// Grid of the correlated field (SPEC defaults: 2 x 2 x 2 over the TMA square, 0-10 km).
struct WindGridSettings {
  int nx = 2;  ///< nodes east
  int ny = 2;  ///< nodes north
  int nz = 2;  ///< nodes up
  real half_width_m = 0;  ///< the grid spans [-w, w] east and north; 0 means the TMA radius
  real z_min_m = 0;
  real z_max_m = 10000.0f;
};

struct WindSettings {
  WindKind kind = WindKind::Correlated;
  real iid_sigma_mps = 2.0f;  ///< IidGaussian only: sigma of each component, uniform field
  WindCorrelationSettings correlation;  ///< Correlated only
  WindGridSettings grid;                ///< Correlated only
  NominalWindSettings nominal;
};

/// Throws std::invalid_argument naming the setting (e.g. "wind.correlation.beta_per_m"),
/// its value and the allowed range when a value is out of range or a table is not
/// increasing. A config loader adds the file name.
void validate_wind_settings(const WindSettings& s);

} // namespace tma
