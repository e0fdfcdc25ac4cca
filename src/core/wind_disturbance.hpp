#pragma once
/// @file wind_disturbance.hpp
/// @brief The disturbance interface of a rollout: host-device calls that every backend and
/// the plant use. One realisation (a WindState) is shared by all aircraft of a (particle,
/// sample), so nearby aircraft see correlated wind.
///
///   WindState s;                    // per realisation
///   wind_begin(m, rng, s);          // step 0: W(0) = Q-hat v(0)
///   ... wind_at(m, s, x, y, z, t)   // wind for an aircraft during the step
///   wind_advance(m, rng, s);        // next step: W(k+1) = a W(k) + Q v(k+1)
///
/// The random numbers come from the caller's RngStream (counter-based, so runs replay and
/// the CPU and the GPU draw the same field). A step is wind_step: its normals in draw order,
/// then each node's rows by wind_node_rows; the GPU spreads both over a particle's warps
/// (normals by RngStream::normal_pair_at), the CPU does them in turn.
#include "aircraft_state.hpp"
#include "hd.hpp"
#include "philox.hpp"
#include "wind_grid.hpp"
#include "wind_model.hpp"
#include "wind_nominal.hpp"

namespace tma {

/// Standard normals one step of the realisation draws, in the order they are drawn:
/// Correlated: v_X(k) for every node, then v_Y(k); IidGaussian: one for u, one for v.
TMA_HD inline int wind_normals_per_step(const WindModel& m) {
  if (m.kind == WindKind::Correlated) return 2 * wind_grid_size(m.grid);
  return m.kind == WindKind::IidGaussian ? 2 : 0;
}

/// Rows of a realisation: the node values it updates each step, u of every node then v
/// (IidGaussian: node 0 only). Row r pairs with WindState u_mps[r] (r < nodes) or
/// v_mps[r - nodes].
TMA_HD inline int wind_rows(const WindModel& m) { return wind_normals_per_step(m); }

/// Entries of row `node` of a factor's lower triangle with its rows padded with zeros to a
/// multiple of four (the GPU's copy in shared memory): node + 1 rounded up.
TMA_HD inline int wind_padded_row_length(int node) { return (node + 4) / 4 * 4; }

/// Row stride of that copy: n rounded up to a multiple of four, so that every row starts on
/// a 16-byte boundary (row `node` at node * stride; entries past its padded length unused).
TMA_HD inline int wind_padded_row_stride(int n) { return (n + 3) / 4 * 4; }

/// New values of the two rows of node `node` (its u, row node, and its v, row nodes + node,
/// of `nodes` nodes), updated in place from their current values and this step's normals
/// (wind_normals_per_step of them, in draw order), with `factor_row` the row of the factor
/// this step uses: row `node` of Q-hat on the first step, of Q after, of which `count`
/// entries are read: node + 1, or more where the row and the normals past it are padded (the
/// entries past node must then be zero and the normals past them finite). Correlated: row
/// `node` of W_X(0) = Q-hat v_X(0) and W_Y(0) = Q-hat v_Y(0) on the first step and of
/// W(k+1) = a W(k) + Q v(k+1) after, Q lower triangular, u and v independent; IidGaussian: a
/// fresh independent draw (factor_row unused). u and v share each pass over the factor's
/// row, four entries to a pass (padding only adds zeros); each sum runs in turn. A node reads
/// only its own current values, so the nodes of a step can be updated in any order or in
/// parallel.
TMA_HD inline void wind_node_rows_from(const WindModel& m, bool first_step, int node, int nodes,
                                       const real* normals, const real* factor_row, int count, real& u, real& v) {
  if (m.kind == WindKind::IidGaussian) {
    u = m.iid_sigma_mps * normals[node];
    v = m.iid_sigma_mps * normals[nodes + node];
    return;
  }
  const real* vx = normals;          // v_X(k)
  const real* vy = normals + nodes;  // v_Y(k)
  real acc_u = first_step ? 0.0f : m.a * u;
  real acc_v = first_step ? 0.0f : m.a * v;
  int j = 0;
  TMA_ROLLED_LOOP
  for (; j + 4 <= count; j += 4) {
    for (int e = 0; e < 4; ++e) {
      acc_u += factor_row[j + e] * vx[j + e];
      acc_v += factor_row[j + e] * vy[j + e];
    }
  }
  for (; j < count; ++j) {
    acc_u += factor_row[j] * vx[j];
    acc_v += factor_row[j] * vy[j];
  }
  u = acc_u;
  v = acc_v;
}

/// wind_node_rows_from with the factor's row in the model's row-major n x n arrays.
TMA_HD inline void wind_node_rows(const WindModel& m, bool first_step, int node, const real* normals, WindState& s) {
  const int n = wind_rows(m) / 2;
  const real* factor = first_step ? m.q0 : m.q;
  const real* row = m.kind == WindKind::Correlated ? factor + node * n : nullptr;
  wind_node_rows_from(m, first_step, node, n, normals, row, node + 1, s.u_mps[node], s.v_mps[node]);
}

/// Philox blocks' worth of a step's normals ("quads", two pairs each): step k's normals are
/// pairs k * pairs .. k * pairs + pairs - 1 of the stream, pairs = wind_normals_per_step / 2.
TMA_HD inline int wind_quads_per_step(const WindModel& m) { return (wind_normals_per_step(m) / 2 + 1) / 2; }

/// Draws quad q of step k (pairs 2q and 2q + 1 of the step, the second only if the step
/// has it) into normals[4q ..], as RngStream::normal() would return them in turn: from one
/// Philox block when the step starts on an even pair, else pair by pair. The GPU's warps
/// each draw some quads of a step; the quads of a step may be drawn in any order.
TMA_HD inline void wind_draw_quad(const WindModel& m, const RngStream& rng, int k, int q, real* normals) {
  const int pairs = wind_normals_per_step(m) / 2;
  const std::uint32_t first_pair = static_cast<std::uint32_t>(k * pairs);
  const int p = 2 * q;
  if (first_pair % 2 == 0 && p + 1 < pairs) {
    rng.normal_quad_at((first_pair + static_cast<std::uint32_t>(p)) / 2, normals + 2 * p);
    return;
  }
  rng.normal_pair_at(first_pair + static_cast<std::uint32_t>(p), normals[2 * p], normals[2 * p + 1]);
  if (p + 1 < pairs) {
    rng.normal_pair_at(first_pair + static_cast<std::uint32_t>(p + 1), normals[2 * p + 2], normals[2 * p + 3]);
  }
}

/// One step of the realisation: draws the step's normals from the caller's stream in order,
/// then updates every node's rows.
TMA_HD inline void wind_step(const WindModel& m, bool first_step, RngStream& rng, WindState& s) {
  real normals[2 * kMaxWindPoints];
  const int count = wind_normals_per_step(m);
  for (int j = 0; j < count; ++j) normals[j] = rng.normal();
  for (int node = 0; node < count / 2; ++node) wind_node_rows(m, first_step, node, normals, s);
}

/// Draws the error of the first step. Correlated: W_X(0) = Q-hat v_X(0), W_Y(0) = Q-hat
/// v_Y(0), the stationary distribution N(0, R), u and v independent.
TMA_HD inline void wind_begin(const WindModel& m, RngStream& rng, WindState& s) { wind_step(m, true, rng, s); }

/// Moves the realisation on by one step dt. Correlated: W(k+1) = a W(k) + Q v(k+1), which
/// keeps N(0, R) and gives the lag-one correlation a = exp(-dt / G_t). IidGaussian: a fresh
/// independent draw.
TMA_HD inline void wind_advance(const WindModel& m, RngStream& rng, WindState& s) { wind_step(m, false, rng, s); }

/// Wind at a position during the current step from the realisation's node values (u and
/// v of each node; nullptr: none, the nominal wind alone): nominal at (z, t) plus the
/// error (uniform for IidGaussian, tri-linear from the grid for Correlated). With
/// WindKind::None it is exactly the nominal wind.
TMA_HD inline Wind wind_at_nodes(const WindModel& m, const real* u_mps, const real* v_mps, real x_m, real y_m,
                                 real z_m, real t_s) {
  Wind w = wind_nominal_at(m.nominal, z_m, t_s);
  if (u_mps == nullptr) return w;
  if (m.kind == WindKind::IidGaussian) {
    w.u_mps += u_mps[0];
    w.v_mps += v_mps[0];
  } else if (m.kind == WindKind::Correlated) {
    const Wind e = wind_grid_interpolate(m.grid, u_mps, v_mps, x_m, y_m, z_m);
    w.u_mps += e.u_mps;
    w.v_mps += e.v_mps;
  }
  return w;
}

/// Wind at a position during the current step of realisation s.
TMA_HD inline Wind wind_at(const WindModel& m, const WindState& s, real x_m, real y_m, real z_m, real t_s) {
  return wind_at_nodes(m, s.u_mps, s.v_mps, x_m, y_m, z_m, t_s);
}

} // namespace tma
