#pragma once
/// @file wind_test_settings.hpp
/// @brief Settings shared by the wind tests. The report's defaults make the field almost
/// uniform over a TMA and frozen over a horizon (SPEC E9), which would let a broken model
/// pass, so most statistics use short scales: G_t = 30 s (a = exp(-1/3) at dt = 10 s) and
/// beta = 1e-4 per m on a 3 x 3 x 2 grid of 10 km spacing, where neighbours correlate at
/// exp(-1) and corners barely at all.
#include "core/model_settings.hpp"
#include "core/wind_settings.hpp"

namespace tma::test {

inline WindSettings short_scale_wind() {
  WindSettings s;
  s.kind = WindKind::Correlated;
  s.correlation.beta_per_m = 1e-4f;
  s.correlation.gamma_per_m = 2e-4f;  // exp(-1) between the two 5 km-apart levels
  s.correlation.time_scale_s = 30.0f;
  s.grid.nx = 3;
  s.grid.ny = 3;
  s.grid.nz = 2;
  s.grid.half_width_m = 10000.0f;
  s.grid.z_min_m = 0.0f;
  s.grid.z_max_m = 5000.0f;
  return s;
}

/// The prediction model's defaults (dt = 10 s, TMA radius 30 km).
inline ModelSettings default_model() { return ModelSettings{}; }

} // namespace tma::test
