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

/// How the plan is chosen (report "Final Sample Selection").
enum class FinalSelection {
  /// The report's: the particle of the last iteration with the largest product of its
  /// aircraft's weights.
  LastIteration,
  /// The best particle of any iteration whose weights took at least incumbent_min_samples
  /// samples, ranked per sample (final_selection.hpp). Resampling is per aircraft, so late
  /// in a run an aircraft's plans and its neighbours' are mixed across particles, and with
  /// hundreds of samples behind each weight no particle may hold every aircraft feasible:
  /// on the bench scenario (N = 10, L = 10,240, the report's schedule) every plan chosen
  /// at J_max = 100 failed a constraint in the winds it was scored in afterwards, while
  /// those of J_max = 50 held in all of them (tma-bench, README "The GPU backend").
  BestOfIterations,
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
  FinalSelection final_selection = FinalSelection::LastIteration;
  /// BestOfIterations: the fewest samples an iteration's weights need for its best particle
  /// to compete (the first iterations' 3 to 8 samples let a lucky plan look best), and the
  /// winds the best of the earlier iterations and the last one are compared in at the end.
  int incumbent_min_samples = 32;
  int final_selection_samples = 128;
  /// BestOfIterations: stop once the best plan has not improved for this many iterations
  /// that compete (0: run to J_max), the adaptive end of a run (issue 21 item 2).
  int stop_after_stalled_iterations = 0;
};

/// Total samples per particle over a full update (SPEC E1: 15,362 with the defaults).
inline long long total_samples_per_particle(const SmcSettings& s) {
  long long n = 0;
  for (int j = 1; j <= s.iterations; ++j) n += s.schedule.samples(j);
  return n;
}

} // namespace tma
