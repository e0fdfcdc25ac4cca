#include "cpu_backend.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rollout.hpp"
#include "smc_kernels.hpp"

namespace tma {

namespace {
constexpr double kNegInf = -std::numeric_limits<double>::infinity();
}  // namespace

CpuBackend::CpuBackend(int threads) : pool_(threads) {}

BackendStatus CpuBackend::load(const SmcProblem& problem, const SmcSettings& settings,
                               std::uint32_t update, const std::vector<Control>& warm_controls,
                               const std::vector<unsigned char>& warm_mask) {
  if (problem.n_aircraft() < 1 || problem.n_aircraft() > kMaxAircraft) {
    return BackendStatus::failure("aircraft count out of range [1, 64]");
  }
  if (problem.model.horizon < 1 || problem.model.horizon > kMaxHorizon) {
    return BackendStatus::failure("horizon out of range [1, 32]");
  }
  problem_ = problem;
  view_ = problem_.view();
  settings_ = settings;
  update_ = update;
  n_ = problem_.n_aircraft();
  h_ = problem_.model.horizon;
  const int particles = settings_.particles;
  controls_.assign(static_cast<std::size_t>(particles) * stride(), Control{});
  scratch_.assign(controls_.size(), Control{});
  log_w_.assign(static_cast<std::size_t>(particles) * static_cast<std::size_t>(n_), 0.0);
  survival_.assign(log_w_.size(), 0.0);
  ancestors_.assign(static_cast<std::size_t>(particles) * static_cast<std::size_t>(n_), 0);
  cdf_.assign(static_cast<std::size_t>(particles), 0.0);
  const bool warm = settings_.warm_start && warm_controls.size() == stride();
  const int warm_particles =
      warm ? std::max(1, static_cast<int>(settings_.warm_start_fraction * particles)) : 0;
  const EnvelopeLimits env = problem_.model.envelope;
  pool_.parallel_for(particles, [&](int begin, int end) {
    for (int l = begin; l < end; ++l) {
      RngStream rng(settings_.seed, RngPurpose::InitialControls, update_, 0,
                    static_cast<std::uint32_t>(l), 0);
      Control* c = &controls_[static_cast<std::size_t>(l) * stride()];
      for (int i = 0; i < n_; ++i) {
        const EnvelopeLimits phase = task_envelope(env, problem_.tasks[static_cast<std::size_t>(i)]);
        for (int k = 0; k < h_; ++k) {
          const std::size_t idx = static_cast<std::size_t>(i * h_ + k);
          const Control uniform = uniform_control(phase, rng);  // drawn always: same stream use
          if (l < warm_particles && warm_mask[static_cast<std::size_t>(i)] != 0) {
            c[idx] = l == 0 ? warm_controls[idx]
                            : perturb_control(phase, settings_.perturbation, warm_controls[idx], rng);
          } else {
            c[idx] = settings_.hold_initial_controls && k > 0 ? c[idx - 1] : uniform;
          }
        }
        if (limits_control_changes(phase)) {
          limit_plan_changes(phase, flown_control(problem_.tasks[static_cast<std::size_t>(i)]), c + i * h_, h_);
        }
      }
    }
  });
  last_iteration_ = 0;
  return BackendStatus::success();
}

BackendStatus CpuBackend::evaluate(int iteration, int samples) {
  const int particles = settings_.particles;
  pool_.parallel_for(particles, [&](int begin, int end) {
    RolloutAircraft out[kMaxAircraft];
    std::vector<ControlTrig> trig(stride());
    std::vector<AirTrackStep> tracks(stride());
    for (int l = begin; l < end; ++l) {
      double* lw = &log_w_[static_cast<std::size_t>(l) * static_cast<std::size_t>(n_)];
      double* held = &survival_[static_cast<std::size_t>(l) * static_cast<std::size_t>(n_)];
      std::fill(lw, lw + n_, 0.0);
      std::fill(held, held + n_, 0.0);
      const Control* c = &controls_[static_cast<std::size_t>(l) * stride()];
      // Shared by the samples: the controls' trigonometry and each aircraft's wind-free track.
      for (std::size_t k = 0; k < stride(); ++k) trig[k] = control_trig(c[k]);
      for (int i = 0; i < n_; ++i) air_track(view_, i, c, trig.data(), &tracks[static_cast<std::size_t>(i) * h_]);
      for (int s = 0; s < samples; ++s) {
        RngStream rng(settings_.seed, RngPurpose::Disturbance, update_,
                      static_cast<std::uint32_t>(iteration), static_cast<std::uint32_t>(l),
                      static_cast<std::uint32_t>(s));
        rollout_sample(view_, c, &rng, out, RolloutRecord{}, trig.data(), tracks.data());
        for (int i = 0; i < n_; ++i) {
          held[i] += sample_survival(out[i]);
          if (lw[i] != kNegInf) lw[i] += sample_log_weight(out[i]);
        }
      }
    }
  });
  last_iteration_ = iteration;
  last_samples_ = samples;
  return BackendStatus::success();
}

BackendStatus CpuBackend::best(BestParticle& out) {
  if (last_iteration_ == 0) return BackendStatus::failure("no iteration evaluated");
  int best_l = 0;
  ParticleRank best_rank = particle_rank(log_w_.data(), survival_.data(), n_);
  for (int l = 1; l < settings_.particles; ++l) {
    const std::size_t at = static_cast<std::size_t>(l) * static_cast<std::size_t>(n_);
    const ParticleRank r = particle_rank(&log_w_[at], &survival_[at], n_);
    if (ranks_above(r, best_rank)) {
      best_l = l;
      best_rank = r;
    }
  }
  out.particle = best_l;
  out.iteration = last_iteration_;
  out.samples = last_samples_;
  out.failed_aircraft = best_rank.failed;
  const Control* c = &controls_[static_cast<std::size_t>(best_l) * stride()];
  out.controls.assign(c, c + stride());
  const double* lw = &log_w_[static_cast<std::size_t>(best_l) * static_cast<std::size_t>(n_)];
  out.log_weight.assign(lw, lw + n_);
  out.survival.assign(&survival_[static_cast<std::size_t>(best_l) * static_cast<std::size_t>(n_)],
                      &survival_[static_cast<std::size_t>(best_l) * static_cast<std::size_t>(n_)] + n_);
  return BackendStatus::success();
}

BackendStatus CpuBackend::resample_and_perturb(int iteration) {
  const int particles = settings_.particles;
  // Ancestors per aircraft (systematic resampling, Kitagawa 1996).
  std::vector<int>& ancestors = ancestors_;
  std::vector<double>& cdf = cdf_;
  for (int i = 0; i < n_; ++i) {
    double max_lw = kNegInf;
    for (int l = 0; l < particles; ++l) max_lw = std::max(max_lw, log_w_[static_cast<std::size_t>(l * n_ + i)]);
    const bool any_feasible = max_lw != kNegInf;
    double max_key = kNegInf;
    for (int l = 0; l < particles; ++l) {
      const std::size_t at = static_cast<std::size_t>(l * n_ + i);
      const double key = resampling_log_weight(log_w_[at], survival_[at], last_samples_, any_feasible,
                                               settings_.infeasible_survival_gain, h_);
      cdf[static_cast<std::size_t>(l)] = key;  // the keys for now, the CDF below
      max_key = std::max(max_key, key);
    }
    double total = 0.0;
    for (int l = 0; l < particles; ++l) {
      const double key = cdf[static_cast<std::size_t>(l)];
      total += key == kNegInf ? 0.0 : std::exp(key - max_key);
      cdf[static_cast<std::size_t>(l)] = total;
    }
    for (double& v : cdf) v /= total;
    cdf.back() = 1.0;
    RngStream rng(settings_.seed, RngPurpose::Resampling, update_,
                  static_cast<std::uint32_t>(iteration), 0, static_cast<std::uint32_t>(i));
    const double u0 = rng.uniform();
    for (int l = 0; l < particles; ++l) {
      ancestors[static_cast<std::size_t>(l * n_ + i)] = systematic_ancestor(cdf.data(), particles, u0, l);
    }
  }
  const EnvelopeLimits env = problem_.model.envelope;
  pool_.parallel_for(particles, [&](int begin, int end) {
    for (int l = begin; l < end; ++l) {
      RngStream rng(settings_.seed, RngPurpose::Perturbation, update_,
                    static_cast<std::uint32_t>(iteration), static_cast<std::uint32_t>(l), 0);
      for (int i = 0; i < n_; ++i) {
        const int a = ancestors[static_cast<std::size_t>(l * n_ + i)];
        const Control* src = &controls_[static_cast<std::size_t>(a) * stride() + static_cast<std::size_t>(i * h_)];
        Control* dst = &scratch_[static_cast<std::size_t>(l) * stride() + static_cast<std::size_t>(i * h_)];
        const EnvelopeLimits phase = task_envelope(env, problem_.tasks[static_cast<std::size_t>(i)]);
        perturb_plan(phase, settings_.perturbation, flown_control(problem_.tasks[static_cast<std::size_t>(i)]), src,
                     dst, h_, rng);
      }
    }
  });
  controls_.swap(scratch_);
  return BackendStatus::success();
}

} // namespace tma
