#pragma once
/// @file wind_disturbance.hpp
/// @brief The disturbance interface of a rollout: three host-device calls that every
/// backend and the plant use. One realisation (a WindState) is shared by all aircraft of a
/// (particle, sample), so nearby aircraft see correlated wind.
///
///   WindState s;                    // per realisation
///   wind_begin(m, rng, s);          // step 0: W(0) = Q-hat v(0)
///   ... wind_at(m, s, x, y, z, t)   // wind for an aircraft during the step
///   wind_advance(m, rng, s);        // next step: W(k+1) = a W(k) + Q v(k+1)
///
/// The random numbers come from the caller's RngStream (counter-based, so runs replay and
/// the CPU and the GPU draw the same field).
#include "aircraft_state.hpp"
#include "hd.hpp"
#include "philox.hpp"
#include "wind_grid.hpp"
#include "wind_model.hpp"
#include "wind_nominal.hpp"

namespace tma {

/// w <- a w + L v with v fresh standard normals and L lower triangular, row-major, n x n:
/// one component's update of the report's linear Gaussian model. The normals are drawn
/// first, in node order, so the draw sequence does not depend on L.
TMA_HD inline void wind_ar1_update(const real* l, int n, real a, RngStream& rng, real* w) {
  real v[kMaxWindPoints];
  for (int j = 0; j < n; ++j) v[j] = rng.normal();
  for (int i = 0; i < n; ++i) {
    const real* row = l + i * n;
    real acc = a * w[i];
    for (int j = 0; j <= i; ++j) acc += row[j] * v[j];
    w[i] = acc;
  }
}

/// Draws the error of the first step. Correlated: W_X(0) = Q-hat v_X(0), W_Y(0) = Q-hat
/// v_Y(0), the stationary distribution N(0, R), u and v independent.
TMA_HD inline void wind_begin(const WindModel& m, RngStream& rng, WindState& s) {
  if (m.kind == WindKind::IidGaussian) {
    s.u_mps[0] = m.iid_sigma_mps * rng.normal();
    s.v_mps[0] = m.iid_sigma_mps * rng.normal();
  } else if (m.kind == WindKind::Correlated) {
    const int n = wind_grid_size(m.grid);
    for (int i = 0; i < n; ++i) s.u_mps[i] = s.v_mps[i] = 0.0f;
    wind_ar1_update(m.q0, n, 0.0f, rng, s.u_mps);
    wind_ar1_update(m.q0, n, 0.0f, rng, s.v_mps);
  }
}

/// Moves the realisation on by one step dt. Correlated: W(k+1) = a W(k) + Q v(k+1), which
/// keeps N(0, R) and gives the lag-one correlation a = exp(-dt / G_t). IidGaussian: a fresh
/// independent draw.
TMA_HD inline void wind_advance(const WindModel& m, RngStream& rng, WindState& s) {
  if (m.kind == WindKind::IidGaussian) {
    wind_begin(m, rng, s);
  } else if (m.kind == WindKind::Correlated) {
    const int n = wind_grid_size(m.grid);
    wind_ar1_update(m.q, n, m.a, rng, s.u_mps);
    wind_ar1_update(m.q, n, m.a, rng, s.v_mps);
  }
}

/// Wind at a position during the current step: nominal at (z, t) plus the realisation's
/// error (uniform for IidGaussian, tri-linear from the grid for Correlated). With
/// WindKind::None it is exactly the nominal wind.
TMA_HD inline Wind wind_at(const WindModel& m, const WindState& s, real x_m, real y_m, real z_m,
                           real t_s) {
  Wind w = wind_nominal_at(m.nominal, z_m, t_s);
  if (m.kind == WindKind::IidGaussian) {
    w.u_mps += s.u_mps[0];
    w.v_mps += s.v_mps[0];
  } else if (m.kind == WindKind::Correlated) {
    const Wind e = wind_grid_interpolate(m.grid, s.u_mps, s.v_mps, x_m, y_m, z_m);
    w.u_mps += e.u_mps;
    w.v_mps += e.v_mps;
  }
  return w;
}

} // namespace tma
