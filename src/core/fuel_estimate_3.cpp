#include "fuel_estimate_3.hpp"

#include <algorithm>
#include <cmath>

#include "angles.hpp"
#include "fuel_estimate_1.hpp"
#include "fuel_step.hpp"
#include "local_linear_smoother.hpp"
#include "pchip.hpp"

namespace tma {
namespace {

/// One recorded quantity of a run: times, (smoothed) values and curve slopes.
struct Curve {
  std::vector<double> value;
  std::vector<double> slope;
};

Curve make_curve(const std::vector<double>& t, std::vector<double> v, double half_window_s) {
  Curve c;
  c.value = smooth_local_linear(t, v, half_window_s);
  c.slope = pchip_slopes(t, c.value);
  return c;
}

/// The dense, smoothed track of one run of samples [begin, end].
std::vector<RecordedSample> dense_run(const std::vector<RecordedSample>& track, std::size_t begin, std::size_t end,
                                      const FuelEstimate3Settings& settings) {
  std::vector<double> t, x, y, z, v, chi;
  double chi_unwrapped = track[begin].state.chi_rad;
  for (std::size_t k = begin; k <= end; ++k) {
    const AircraftState& s = track[k].state;
    // Heading on the real line, so the curve turns the short way between samples.
    if (k > begin) chi_unwrapped += wrap_pi(s.chi_rad - track[k - 1].state.chi_rad);
    t.push_back(track[k].time_s);
    x.push_back(s.x_m);
    y.push_back(s.y_m);
    z.push_back(s.z_m);
    v.push_back(s.tas_mps);
    chi.push_back(chi_unwrapped);
  }
  const double w = settings.smoothing_half_window_s;
  const Curve cx = make_curve(t, x, w), cy = make_curve(t, y, w), cz = make_curve(t, z, w),
              cv = make_curve(t, v, w), cchi = make_curve(t, chi, w);
  std::vector<RecordedSample> out;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double dt = t[k + 1] - t[k];
    const int n = std::max(1, static_cast<int>(std::ceil(dt / settings.substep_s - 1e-9)));
    for (int j = 0; j < n; ++j) {
      const double tj = t[k] + dt * j / n;
      RecordedSample r;
      r.time_s = tj;
      r.config = track[begin + k].config;
      r.state.x_m = static_cast<real>(pchip_value(t, cx.value, cx.slope, k, tj));
      r.state.y_m = static_cast<real>(pchip_value(t, cy.value, cy.slope, k, tj));
      r.state.z_m = static_cast<real>(pchip_value(t, cz.value, cz.slope, k, tj));
      r.state.tas_mps = static_cast<real>(pchip_value(t, cv.value, cv.slope, k, tj));
      r.state.chi_rad = wrap_pi(static_cast<real>(pchip_value(t, cchi.value, cchi.slope, k, tj)));
      out.push_back(r);
    }
  }
  RecordedSample last;
  last.time_s = t.back();
  last.config = track[end].config;
  last.state = track[end].state;
  last.state.x_m = static_cast<real>(cx.value.back());
  last.state.y_m = static_cast<real>(cy.value.back());
  last.state.z_m = static_cast<real>(cz.value.back());
  last.state.tas_mps = static_cast<real>(cv.value.back());
  last.state.chi_rad = wrap_pi(static_cast<real>(cchi.value.back()));
  out.push_back(last);
  return out;
}

void append(FuelEstimate& total, FuelEstimate&& part) {
  total.fuel_kg += part.fuel_kg;
  total.final_mass_kg = part.final_mass_kg;
  total.rejected_steps += part.rejected_steps;
  total.above_max += part.above_max;
  total.below_idle += part.below_idle;
  for (FuelEstimateStep& s : part.steps) total.steps.push_back(s);
}

}  // namespace

FuelEstimate fuel_estimate_3(const PerformanceParams& p, const std::vector<RecordedSample>& track,
                             real start_mass_kg, const FuelEstimate3Settings& settings) {
  FuelEstimate out;
  out.final_mass_kg = start_mass_kg;
  std::size_t k = 0;
  while (k + 1 < track.size()) {
    // A run: consecutive pairs that are usable steps.
    std::size_t end = k;
    while (end + 1 < track.size() && usable_step(track[end].state, track[end + 1].state,
                                                 track[end + 1].time_s - track[end].time_s,
                                                 track[end].state.tas_mps, settings.step)) {
      ++end;
    }
    if (end == k) {
      ++out.rejected_steps;
      ++k;
      continue;
    }
    append(out, fuel_estimate_1(p, dense_run(track, k, end, settings), out.final_mass_kg, settings.step));
    k = end;
  }
  return out;
}

} // namespace tma
