#pragma once
/// @file wind_grid.hpp
/// @brief Node positions of the wind grid and tri-linear interpolation of node values to a
/// position (report section "Wind Model": "the wind error for individual aircraft is then
/// obtained by tri-linear interpolation between the grid points"). Positions outside the
/// grid are clamped to its boundary, so the field is held constant beyond it.
#include "aircraft_state.hpp"
#include "hd.hpp"
#include "wind_model.hpp"

namespace tma {

TMA_HD inline int wind_grid_size(const WindGrid& g) { return g.nx * g.ny * g.nz; }

TMA_HD inline int wind_grid_index(const WindGrid& g, int ix, int iy, int iz) {
  return (iz * g.ny + iy) * g.nx + ix;
}

/// Position of a node along one axis.
TMA_HD inline real wind_grid_coord(real origin_m, real spacing_m, int i) {
  return origin_m + spacing_m * static_cast<real>(i);
}

/// The two nodes around a coordinate along one axis and the fraction t between them.
struct AxisCell {
  int i0;
  int i1;
  real t;
};

TMA_HD inline AxisCell wind_axis_cell(int n, real origin_m, real spacing_m, real p_m) {
  if (n < 2) return AxisCell{0, 0, 0.0f};
  real f = (p_m - origin_m) / spacing_m;
  const real last = static_cast<real>(n - 1);
  // Clamp to the boundary. Written so that NaN (a diverged rollout state) lands on node 0:
  // every comparison with NaN is false, and a NaN cast to int would index out of bounds.
  f = f > 0.0f ? (f < last ? f : last) : 0.0f;
  int i0 = static_cast<int>(f);
  if (i0 > n - 2) i0 = n - 2;  // f == last: the upper cell, t = 1
  return AxisCell{i0, i0 + 1, f - static_cast<real>(i0)};
}

/// The eight nodes around a position and their tri-linear weights (products of (1 - t)
/// and t per axis, summing to 1). At a node the weights are exactly 0 or 1, so the node's
/// value comes back bit for bit. Along a single-node axis both corners are that node.
struct GridStencil {
  int index[8];
  real weight[8];
};

TMA_HD inline GridStencil wind_grid_stencil(const WindGrid& g, real x_m, real y_m, real z_m) {
  const AxisCell cx = wind_axis_cell(g.nx, g.x0_m, g.dx_m, x_m);
  const AxisCell cy = wind_axis_cell(g.ny, g.y0_m, g.dy_m, y_m);
  const AxisCell cz = wind_axis_cell(g.nz, g.z0_m, g.dz_m, z_m);
  // Corner indices as the lower corner's plus a step per axis (0 along a one-node axis):
  // the same indices as wind_grid_index of each corner, for a few adds instead of eight
  // index products.
  const int base = wind_grid_index(g, cx.i0, cy.i0, cz.i0);
  const int step_x = cx.i1 - cx.i0, step_y = (cy.i1 - cy.i0) * g.nx, step_z = (cz.i1 - cz.i0) * g.nx * g.ny;
  GridStencil st;
  for (int corner = 0; corner < 8; ++corner) {
    const bool hx = (corner & 1) != 0, hy = (corner & 2) != 0, hz = (corner & 4) != 0;
    st.index[corner] = base + (hx ? step_x : 0) + (hy ? step_y : 0) + (hz ? step_z : 0);
    st.weight[corner] = (hx ? cx.t : 1.0f - cx.t) * (hy ? cy.t : 1.0f - cy.t) * (hz ? cz.t : 1.0f - cz.t);
  }
  return st;
}

/// Tri-linear interpolation of the node values (u, v) at a position.
TMA_HD inline Wind wind_grid_interpolate(const WindGrid& g, const real* u_mps, const real* v_mps,
                                         real x_m, real y_m, real z_m) {
  const GridStencil st = wind_grid_stencil(g, x_m, y_m, z_m);
  Wind w{0.0f, 0.0f};
  for (int corner = 0; corner < 8; ++corner) {
    w.u_mps += st.weight[corner] * u_mps[st.index[corner]];
    w.v_mps += st.weight[corner] * v_mps[st.index[corner]];
  }
  return w;
}

} // namespace tma
