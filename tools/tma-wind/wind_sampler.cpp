#include "wind_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/philox.hpp"
#include "core/wind_covariance.hpp"
#include "core/wind_disturbance.hpp"

namespace tma::wind_tool {

namespace {
double sd(double sum, double sum_sq, int n) {
  if (n < 2) return 0.0;
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, (sum_sq - n * mean * mean) / (n - 1)));
}
}  // namespace

double SampleStats::sd_u(int n) const { return sd(sum_u, sum_uu, n); }
double SampleStats::sd_v(int n) const { return sd(sum_v, sum_vv, n); }

std::vector<SampleStats> sample_wind(const WindModel& model, const std::vector<WindSample>& samples, int realisations,
                                     std::uint64_t seed, std::ostream& csv, const std::function<void(int)>& progress) {
  // Visit the samples step by step; within a step, in the order given.
  std::vector<std::size_t> order(samples.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return samples[a].step < samples[b].step; });
  std::vector<SampleStats> stats(samples.size());
  csv << "realisation,sample,t_s,x_m,y_m,z_m,u_mps,v_mps\n";
  for (int r = 0; r < realisations; ++r) {
    RngStream rng(seed, RngPurpose::Disturbance, 0, 0, static_cast<std::uint32_t>(r), 0);
    WindState state;
    wind_begin(model, rng, state);
    int step = 0;
    for (std::size_t i : order) {
      const WindSample& s = samples[i];
      for (; step < s.step; ++step) wind_advance(model, rng, state);
      const Wind w = wind_at(model, state, s.at.x_m, s.at.y_m, s.at.z_m, static_cast<real>(s.t_s));
      csv << r << ',' << i << ',' << s.t_s << ',' << s.at.x_m << ',' << s.at.y_m << ',' << s.at.z_m << ','
          << w.u_mps << ',' << w.v_mps << '\n';
      SampleStats& st = stats[i];
      st.sum_u += w.u_mps;
      st.sum_v += w.v_mps;
      st.sum_uu += static_cast<double>(w.u_mps) * w.u_mps;
      st.sum_vv += static_cast<double>(w.v_mps) * w.v_mps;
    }
    if (progress) progress(r + 1);
  }
  return stats;
}

double model_sd_mps(const WindSettings& settings, const WindModel& model, const WindPosition& at) {
  if (model.kind == WindKind::IidGaussian) return model.iid_sigma_mps;
  if (model.kind != WindKind::Correlated) return 0.0;
  return std::sqrt(wind_error_covariance(settings.correlation, model.grid, at, at));
}

} // namespace tma::wind_tool
