#pragma once
/// @file wind_iid.hpp
/// @brief The disturbance interface of a rollout and its simplest model: a nominal wind plus
/// an i.i.d. Gaussian error per step, uniform over the TMA. One realisation is shared by
/// all aircraft of a (particle, sample). The correlated Lymperopoulos-Lygeros field plugs in
/// through the same three calls: wind_begin, wind_advance, wind_at.
#include "aircraft_state.hpp"
#include "hd.hpp"
#include "philox.hpp"

namespace tma {

enum class WindKind : int { None = 0, IidGaussian = 1 };

/// Plain description of a wind model (host-device).
struct WindModel {
  WindKind kind = WindKind::IidGaussian;
  real sigma_mps = 2.0f;   ///< standard deviation of each component's error
  real nominal_u_mps = 0;  ///< forecast wind, east
  real nominal_v_mps = 0;  ///< forecast wind, north
};

/// The stochastic part of one realisation at the current step.
struct WindState {
  real u_mps = 0;
  real v_mps = 0;
};

/// Draws the error for the first predicted step.
TMA_HD inline void wind_begin(const WindModel& m, RngStream& rng, WindState& s) {
  if (m.kind == WindKind::None || m.sigma_mps <= 0.0f) {
    s = WindState{};
    return;
  }
  s.u_mps = m.sigma_mps * rng.normal();
  s.v_mps = m.sigma_mps * rng.normal();
}

/// Moves the realisation on by one step (independent draw for the i.i.d. model).
TMA_HD inline void wind_advance(const WindModel& m, RngStream& rng, WindState& s) {
  wind_begin(m, rng, s);
}

/// Wind at a position for the current step.
TMA_HD inline Wind wind_at(const WindModel& m, const WindState& s, real /*x_m*/, real /*y_m*/,
                           real /*z_m*/) {
  return Wind{m.nominal_u_mps + s.u_mps, m.nominal_v_mps + s.v_mps};
}

} // namespace tma
