#pragma once
/// @file wind_sampler.hpp
/// @brief Draws many realisations of the wind and writes the sampled u/v at every sample
/// as CSV, with a per-sample summary to compare against the model.
#include <cstdint>
#include <functional>
#include <ostream>
#include <vector>

#include "core/wind_model.hpp"
#include "core/wind_settings.hpp"
#include "sample_points.hpp"

namespace tma::wind_tool {

struct SampleStats {
  double sum_u = 0, sum_v = 0, sum_uu = 0, sum_vv = 0;
  double mean_u(int n) const { return sum_u / n; }
  double mean_v(int n) const { return sum_v / n; }
  double sd_u(int n) const;  ///< sample standard deviation (n - 1)
  double sd_v(int n) const;
};

/// Writes `realisation,sample,t_s,x_m,y_m,z_m,u_mps,v_mps` (header first), realisation by
/// realisation, steps in order. Realisation r draws from RngStream(seed, Disturbance, 0, 0,
/// r, 0) and evolves exactly as a rollout's field does. `progress` (optional) is called with
/// the realisations done. Returns the per-sample sums, in the order of `samples`.
std::vector<SampleStats> sample_wind(const WindModel& model, const std::vector<WindSample>& samples, int realisations,
                                     std::uint64_t seed, std::ostream& csv,
                                     const std::function<void(int)>& progress = {});

/// The standard deviation of one error component the model gives at a position:
/// sqrt(w^T R w) for the correlated field, sigma for i.i.d., 0 for none.
double model_sd_mps(const WindSettings& settings, const WindModel& model, const WindPosition& at);

} // namespace tma::wind_tool
