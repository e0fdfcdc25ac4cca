#pragma once
/// @file smc_settings.hpp
/// @brief Settings of the SMC optimiser (report Algorithm 1, section 3; SPEC E1 and the
/// defaults table). Every field is a config setting.
#include <cmath>
#include <cstdint>

#include "constants.hpp"

namespace tma {

/// SampleSchedule(J) = floor(base + scale e^(rate J)) (report section "Simulation Setup").
struct SampleSchedule {
  double base = 3.0;
  double scale = 5.0;
  double rate = 0.05;
  /// The schedule's value before it is cut to an int (may be far beyond one, or infinite).
  double samples_exact(int iteration) const { return std::floor(base + scale * std::exp(rate * iteration)); }
  /// SampleSchedule(J), at most kMaxSamples: a value beyond an int's range would make the
  /// cast undefined (a profile's check, solver_config.cpp, rejects such schedules with the
  /// key; found by scripts/fuzz.sh: rate 0.25 gives 3.6e11 samples at J = 100).
  int samples(int iteration) const {
    const double n = samples_exact(iteration);
    return n < static_cast<double>(kMaxSamples) ? static_cast<int>(n) : kMaxSamples;
  }
  static constexpr int kMaxSamples = 1 << 30;
};

/// Gaussian perturbation after resampling, per step, clipped to the bounds (SPEC defaults).
struct PerturbationSigma {
  real throttle = 0.05f;
  real bank_rad = 2.0f * kDegToRad;
  real climb_rad = 0.5f * kDegToRad;
};

struct SmcSettings {
  int particles = 10240;       ///< L
  int iterations = 100;        ///< J_max
  SampleSchedule schedule;
  PerturbationSigma perturbation;
  std::uint64_t seed = 1;
  /// Warm start (report 3.10 shifted plan): particle 0 holds the previous plan shifted one
  /// step; a further fraction holds perturbed copies of it.
  bool warm_start = true;
  double warm_start_fraction = 0.1;
  /// Initial particles hold one uniform control over the whole horizon instead of a new
  /// one each step (perturbations correlated across the horizon: issue 15's smooth plans).
  /// The same random numbers are drawn either way.
  bool hold_initial_controls = false;
  /// When no particle keeps an aircraft feasible, resampling weights its plans by
  /// exp(gain * mean predicted steps held) (smc_kernels.hpp resampling_log_weight).
  double infeasible_survival_gain = 2.0;
  int threads = 0;  ///< CPU backend worker threads; 0 = all hardware threads
};

/// Total samples per particle over a full update (SPEC E1: 15,362 with the defaults).
inline long long total_samples_per_particle(const SmcSettings& s) {
  long long n = 0;
  for (int j = 1; j <= s.iterations; ++j) n += s.schedule.samples(j);
  return n;
}

} // namespace tma
