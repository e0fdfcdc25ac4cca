#pragma once
/// @file wind_model.hpp
/// @brief The wind model as a rollout sees it: a plain struct, copied by value into every
/// ProblemView, holding sizes, scalars and raw pointers into arrays that the host owns
/// (`WindField`), so the CPU backend and a CUDA kernel run the very same code
/// (ARCHITECTURE decision 1). Wind = nominal forecast + stochastic forecast error (report
/// section "Wind Model"); u east, v north (SPEC C4); no vertical wind.
#include "constants.hpp"

namespace tma {

/// Largest wind grid (Nx Ny Nz nodes); checked at start-up. It bounds the stack arrays of
/// WindState, and a Cholesky factor of this size is 16 KB, already heavy per rollout.
constexpr int kMaxWindPoints = 64;

/// Which stochastic forecast error the wind carries.
enum class WindKind : int {
  None = 0,         ///< nominal wind only (also what sigma = 0 becomes, SPEC E9)
  IidGaussian = 1,  ///< one uniform error per step, independent between steps
  Correlated = 2,   ///< Lymperopoulos-Lygeros field: AR(1) in time on a grid, report eq. cov
};

/// How the forecast (nominal) wind varies.
enum class NominalKind : int {
  Constant = 0,    ///< one (u, v) everywhere and always
  Layers = 1,      ///< by altitude, linear between layers, held beyond the ends
  TimeSeries = 2,  ///< forecasts at given times, linear in time, held beyond the ends
};

/// The forecast wind; the tables are host-owned, `count` entries each.
struct NominalWind {
  NominalKind kind = NominalKind::Constant;
  real u_mps = 0;  ///< Constant
  real v_mps = 0;  ///< Constant
  int count = 0;   ///< Layers / TimeSeries: table length
  const real* at = nullptr;     ///< altitude_m (Layers) or time_s (TimeSeries), increasing
  const real* u_table_mps = nullptr;
  const real* v_table_mps = nullptr;
};

/// A regular grid of nodes, x fastest: node (ix, iy, iz) has index (iz ny + iy) nx + ix.
/// An axis with one node has spacing 0 (the field is constant along it).
struct WindGrid {
  int nx = 1, ny = 1, nz = 1;
  real x0_m = 0, y0_m = 0, z0_m = 0;  ///< first node
  real dx_m = 0, dy_m = 0, dz_m = 0;  ///< node spacing
};

/// Everything the per-step wind functions read.
struct WindModel {
  WindKind kind = WindKind::None;  ///< default: calm
  real iid_sigma_mps = 0;          ///< IidGaussian: standard deviation of each component
  WindGrid grid;                   ///< Correlated: where the field lives
  real a = 0;                      ///< Correlated: AR(1) coefficient a = exp(-dt / G_t)
  /// Correlated: Q-hat with Q-hat Q-hat^T = R and Q with Q Q^T = (1 - a^2) R (report eq.
  /// below eq. cov), lower triangular, row-major, n x n with n = nx ny nz.
  const real* q0 = nullptr;
  const real* q = nullptr;
  NominalWind nominal;
};

/// The stochastic part of one realisation at the current step: W_X and W_Y of the report,
/// one value per grid node (IidGaussian uses node 0 only).
struct WindState {
  real u_mps[kMaxWindPoints] = {};
  real v_mps[kMaxWindPoints] = {};
};

} // namespace tma
