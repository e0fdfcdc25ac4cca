#pragma once
/// @file smc_kernels.hpp
/// @brief Per-particle pieces of Algorithm 1 shared by both backends: uniform initial
/// controls, Gaussian perturbation clipped to bounds, and the systematic (Kitagawa)
/// resampling search.
#include <cmath>

#include "aircraft_state.hpp"
#include "hd.hpp"
#include "model_settings.hpp"
#include "philox.hpp"
#include "problem.hpp"
#include "separation.hpp"
#include "smc_settings.hpp"

namespace tma {

TMA_HD inline real clamp_real(real v, real lo, real hi) { return v < lo ? lo : (v > hi ? hi : v); }

/// A control drawn uniformly within the bounds (report 3.2, Algorithm 1 line "initial").
TMA_HD inline Control uniform_control(const EnvelopeLimits& e, RngStream& rng) {
  Control c;
  c.throttle = e.throttle_min + (1.0f - e.throttle_min) * rng.uniform();
  c.bank_rad = -e.bank_max_rad + 2.0f * e.bank_max_rad * rng.uniform();
  c.climb_rad = e.climb_min_rad + (e.climb_max_rad - e.climb_min_rad) * rng.uniform();
  return c;
}

/// Normals perturb_control draws: throttle, bank, climb.
constexpr int kNormalsPerPerturbation = 3;

/// Adds Gaussian white noise and clips to the bounds (Algorithm 1 line "perturb").
TMA_HD inline Control perturb_control(const EnvelopeLimits& e, const PerturbationSigma& p,
                                      Control c, RngStream& rng) {
  c.throttle = clamp_real(c.throttle + p.throttle * rng.normal(), e.throttle_min, 1.0f);
  c.bank_rad = clamp_real(c.bank_rad + p.bank_rad * rng.normal(), -e.bank_max_rad, e.bank_max_rad);
  c.climb_rad = clamp_real(c.climb_rad + p.climb_rad * rng.normal(), e.climb_min_rad, e.climb_max_rad);
  return c;
}

/// Moves c to within the envelope's largest change per step of `from` (limits of 0 do
/// nothing): the projection that keeps every particle's plan within the control rates.
TMA_HD inline Control limit_control_change(const EnvelopeLimits& e, const Control& from, Control c) {
  if (e.throttle_change_max > 0.0f) {
    c.throttle = clamp_real(c.throttle, from.throttle - e.throttle_change_max, from.throttle + e.throttle_change_max);
  }
  if (e.bank_change_max_rad > 0.0f) {
    c.bank_rad = clamp_real(c.bank_rad, from.bank_rad - e.bank_change_max_rad, from.bank_rad + e.bank_change_max_rad);
  }
  if (e.climb_change_max_rad > 0.0f) {
    c.climb_rad = clamp_real(c.climb_rad, from.climb_rad - e.climb_change_max_rad, from.climb_rad + e.climb_change_max_rad);
  }
  return c;
}

/// Applies limit_control_change along one aircraft's plan of h steps, from the control
/// flown now when it is known. The envelope's bounds hold afterwards too: `from` is inside
/// them and the projection moves each control towards it.
TMA_HD inline Control limited_control(const EnvelopeLimits& e, const Control* before, Control c) {
  if (before != nullptr) c = limit_control_change(e, *before, c);
  // A control flown under other limits (a profile changed mid-flight) can lie outside
  // these bounds: the bounds win over the rate.
  c.bank_rad = clamp_real(c.bank_rad, -e.bank_max_rad, e.bank_max_rad);
  c.climb_rad = clamp_real(c.climb_rad, e.climb_min_rad, e.climb_max_rad);
  c.throttle = clamp_real(c.throttle, e.throttle_min, 1.0f);
  return c;
}

TMA_HD inline void limit_plan_changes(const EnvelopeLimits& e, const Control* flown, Control* plan, int h) {
  for (int k = 0; k < h; ++k) plan[k] = limited_control(e, k > 0 ? &plan[k - 1] : flown, plan[k]);
}

/// Whether any change limit is set (the report's formulation has none).
TMA_HD inline bool limits_control_changes(const EnvelopeLimits& e) {
  return e.climb_change_max_rad > 0.0f || e.bank_change_max_rad > 0.0f || e.throttle_change_max > 0.0f;
}

/// Algorithm 1's "perturb" of one aircraft's plan `from` into `to`, then, where change
/// limits are set, limit_plan_changes of the result, in one pass that writes each control
/// once (the GPU's resampling kernel writes global memory; reading back what it wrote
/// doubled that kernel's time). The same plan as perturbing and then limiting.
TMA_HD inline void perturb_plan(const EnvelopeLimits& e, const PerturbationSigma& p, const Control* flown,
                                const Control* from, Control* to, int h, RngStream& rng) {
  const bool limited = limits_control_changes(e);
  Control before = flown != nullptr ? *flown : Control{};
  for (int k = 0; k < h; ++k) {
    Control c = perturb_control(e, p, from[k], rng);
    if (limited) c = limited_control(e, k > 0 || flown != nullptr ? &before : nullptr, c);
    to[k] = c;
    before = c;
  }
}

/// The control an aircraft flies now, when its task knows it (AircraftTask::has_previous).
TMA_HD inline const Control* flown_control(const AircraftTask& t) {
  return t.has_previous != 0 ? &t.previous_control : nullptr;
}

/// Systematic resampling: the ancestor of new particle l is the first index whose
/// cumulative normalised weight reaches (u0 + l) / L. `cdf` is non-decreasing with
/// cdf[L-1] = 1.
TMA_HD inline int systematic_ancestor(const double* cdf, int count, double u0, int l) {
  const double u = (u0 + static_cast<double>(l)) / static_cast<double>(count);
  int lo = 0, hi = count - 1;
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (cdf[mid] >= u) hi = mid;
    else lo = mid + 1;
  }
  return lo;
}

/// The survival of one (particle, aircraft) over an iteration's samples, in one double: the
/// survival steps of its plan (rollout.hpp survival_steps), summed over the samples, less
/// kEnvelopeFailure for each sample in which the plan left the aircraft's envelope (a
/// unary constraint failed: the floor, a speed limit, the fuel). Both parts are exact and
/// can be told apart: the steps sum to less than 2^32 (at most 65,535 samples of at most
/// 65 x 32 + 64) and 2^32 times the failures (at most 2^16) stays under 2^53.
/// Why they are told apart: a rollout stops stepping an aircraft that left its envelope, so
/// from there on it is no longer checked against the others. Ranked by the fewest failed
/// aircraft first, a plan that dived an arrival out of its envelope (past 250 kt) ranked
/// above one where it and the aircraft it met both lost separation, since the other's plan
/// then held; so an arrival that entered close behind a looping one (mixed scenario, test
/// profile with the departure progress term, seed 7) dived, accelerated to 184 m/s and flew
/// into the ground.
constexpr double kEnvelopeFailure = 4294967296.0;  // 2^32

/// The survival of `steps_held` steps summed over samples of which `envelope_failures` left
/// the envelope.
TMA_HD inline double survival_of(int steps_held, int envelope_failures) {
  return static_cast<double>(steps_held) - static_cast<double>(envelope_failures) * kEnvelopeFailure;
}

/// The samples whose plan left the envelope.
TMA_HD inline double survival_envelope_failures(double survival) { return std::ceil(-survival / kEnvelopeFailure); }

/// The steps held, summed over the samples.
TMA_HD inline double survival_steps_held(double survival) {
  return survival + survival_envelope_failures(survival) * kEnvelopeFailure;
}

/// Resampling log-weight of one (particle, aircraft). While some particle keeps the aircraft
/// feasible it is the Algorithm 1 log-weight (-inf for a failure). When none does, zero
/// weights everywhere would leave resampling nothing to select by and the population would
/// drift at random (measured: an arrival given uniform controls stalled into the ground), so
/// the particles are weighted by how long their plan held, exp(gain * mean steps before
/// the first failure), which pulls the population back towards feasibility; the closest
/// approach adds less than one step, and a sample that left the envelope costs H + 1
/// steps, more than any plan can hold.
TMA_HD inline double resampling_log_weight(double log_w, double survival, int samples, bool any_feasible,
                                           double gain_per_step, int horizon) {
  if (any_feasible) return log_w;
  const double per_step = static_cast<double>(kSeparationLevels + 1);
  const double steps = survival_steps_held(survival) / per_step -
                       static_cast<double>(horizon + 1) * survival_envelope_failures(survival);
  return gain_per_step * steps / static_cast<double>(samples);
}

/// What ranks the particles in the final selection (report "Final Sample Selection",
/// extended to infeasible updates): fewest aircraft whose plan left their envelope in any
/// sample, then fewest failed aircraft, then the longest survival of the failed ones'
/// plans, then the largest product of the feasible ones' weights.
struct ParticleRank {
  int left_envelope;      ///< aircraft whose plan left the envelope in some sample
  int failed;
  double survival_steps;  ///< steps held, summed over samples and failed aircraft
  double log_weight;      ///< summed over feasible aircraft
};

/// The rank below every particle's (the start of a search for the best).
TMA_HD inline ParticleRank worst_rank() { return ParticleRank{kMaxAircraft + 1, kMaxAircraft + 1, 0.0, 0.0}; }

TMA_HD inline ParticleRank particle_rank(const double* log_w, const double* survival, int n) {
  ParticleRank r{0, 0, 0.0, 0.0};
  for (int i = 0; i < n; ++i) {
    if (!(log_w[i] > -HUGE_VAL)) {  // -inf: a constraint failed (NaN counts as failed too)
      ++r.failed;
      r.left_envelope += survival_envelope_failures(survival[i]) > 0.0 ? 1 : 0;
      r.survival_steps += survival_steps_held(survival[i]);
    } else {
      r.log_weight += log_w[i];
    }
  }
  return r;
}

/// Strictly better; equal ranks keep the lower particle index (both backends).
TMA_HD inline bool ranks_above(const ParticleRank& a, const ParticleRank& b) {
  if (a.left_envelope != b.left_envelope) return a.left_envelope < b.left_envelope;
  if (a.failed != b.failed) return a.failed < b.failed;
  if (a.survival_steps != b.survival_steps) return a.survival_steps > b.survival_steps;
  return a.log_weight > b.log_weight;
}

} // namespace tma
