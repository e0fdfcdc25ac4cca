#pragma once
/// @file cpu_backend.hpp
/// @brief Multi-threaded CPU RolloutBackend: particles are split over a thread pool; each
/// particle's numbers come from its own counter-based streams, so any thread count gives the
/// same bits.
#include <memory>
#include <vector>

#include "rollout_backend.hpp"
#include "thread_pool.hpp"

namespace tma {

class CpuBackend final : public RolloutBackend {
 public:
  explicit CpuBackend(int threads = 0);
  std::string name() const override { return "cpu"; }
  BackendStatus load(const SmcProblem& problem, const SmcSettings& settings, std::uint32_t update,
                     const std::vector<Control>& warm_controls,
                     const std::vector<unsigned char>& warm_mask) override;
  BackendStatus evaluate(int iteration, int samples) override;
  BackendStatus best(BestParticle& out) override;
  BackendStatus resample_and_perturb(int iteration) override;

  /// Per-(particle, aircraft) log-weights of the last evaluation, particle-major (for tests).
  const std::vector<double>& log_weights() const { return log_w_; }
  /// Per-(particle, aircraft) survival of the last evaluation (smc_kernels.hpp survival_of:
  /// steps held and samples that left the altitude limits), particle-major (for tests).
  const std::vector<double>& survival() const { return survival_; }
  const std::vector<Control>& controls() const { return controls_; }
  /// Replaces every particle's controls (equivalence tests feed both backends the same).
  BackendStatus set_controls(const std::vector<Control>& controls) {
    if (controls.size() != controls_.size()) return BackendStatus::failure("set_controls: size mismatch");
    controls_ = controls;
    return BackendStatus::success();
  }

 private:
  std::size_t stride() const { return static_cast<std::size_t>(n_) * static_cast<std::size_t>(h_); }

  ThreadPool pool_;
  SmcProblem problem_;
  ProblemView view_;
  SmcSettings settings_;
  std::uint32_t update_ = 0;
  int n_ = 0;
  int h_ = 0;
  int last_iteration_ = 0;
  int last_samples_ = 0;
  std::vector<Control> controls_;  ///< [L][N][H]
  std::vector<Control> scratch_;   ///< resampling target
  std::vector<double> log_w_;      ///< [L][N]
  std::vector<double> survival_;   ///< [L][N], smc_kernels.hpp survival_of over the samples
  std::vector<int> ancestors_;     ///< [L][N], resampling scratch sized in load()
  std::vector<double> cdf_;        ///< [L], one aircraft's CDF at a time
};

} // namespace tma
