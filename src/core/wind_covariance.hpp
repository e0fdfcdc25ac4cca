#pragma once
/// @file wind_covariance.hpp
/// @brief Host-side statistics of the Lymperopoulos-Lygeros field (report section "Wind
/// Model"): the covariance R between grid nodes (eq. cov), its Cholesky factor, and the AR(1)
/// coefficient a. Computed once at start-up, in double; Eigen stays inside the .cpp.
#include <vector>

#include "wind_model.hpp"
#include "wind_settings.hpp"

namespace tma {

/// sigma(z) in m/s from the table (linear between entries, held beyond them).
double wind_sigma_mps(const std::vector<SigmaPoint>& table, double z_m);

/// a = exp(-dt / G_t) with G_t = time_scale_s, or 1 / lambda when that is 0.
double wind_ar1_coefficient(const WindCorrelationSettings& c, double dt_s);

/// R between the nodes of `g` at equal times (report eq. cov with t = t'), n x n row-major:
/// R_ij = sigma(z_i) sigma(z_j) exp(-beta |(x_i - x_j, y_i - y_j)|) exp(-gamma |z_i - z_j|).
/// The same R serves W_X and W_Y (isotropic field).
std::vector<double> wind_covariance(const WindCorrelationSettings& c, const WindGrid& g);

/// A position in the local frame (SPEC C1).
struct WindPosition {
  real x_m, y_m, z_m;
};

/// Covariance of one wind-error component between two positions at one time, as the model
/// interpolates the field: w_p^T R w_q with the tri-linear weights w (wind_grid_stencil).
/// With p = q it is the error variance an aircraft sees there.
double wind_error_covariance(const WindCorrelationSettings& c, const WindGrid& g, WindPosition p,
                             WindPosition q);

/// Lower triangular L with L L^T = R (Q-hat of the report), n x n row-major. Throws
/// std::runtime_error with the settings when R is not positive definite (e.g. beta = gamma = 0,
/// or two nodes at one place). Nodes where sigma(z) = 0 are allowed: their rows are zero.
std::vector<double> wind_covariance_factor(const WindCorrelationSettings& c, const WindGrid& g);

} // namespace tma
