#pragma once
/// @file cuda_backend.hpp
/// @brief CUDA RolloutBackend: the particles live on the device for a whole update;
/// disturbance sampling, simulation, constraints, log-weights, per-aircraft resampling,
/// perturbation and best-particle selection all run there, calling the same host-device
/// model as the CPU backend (ARCHITECTURE decisions 1 and 2). Only the chosen plan comes
/// back. This header has no CUDA types, so host-only code can hold one.
#include <memory>

#include "core/rollout_backend.hpp"

namespace tma::gpu {

/// Which generator draws the rollout disturbances on the device.
enum class DisturbanceGenerator {
  Philox,  ///< the core engine's counter-based Philox4x32-10: the very numbers the CPU draws
  Xorwow,  ///< cuRAND XORWOW, the report's choice: other numbers of the same distribution, so
           ///< outside the equivalence tests (one stream per particle, sample and warp)
};

struct CudaBackendSettings {
  int device = 0;  ///< CUDA device ordinal (nothing assumes only one GPU)
  /// Threads per block asked of the rollout kernel (a multiple of 32). It runs a warp per
  /// aircraft of a particle, so a block holds as many whole particles as fit in this many
  /// threads, at least one (at most 1,024 threads): N = 10 takes 320 threads a particle.
  int evaluate_block_size = 128;
  DisturbanceGenerator disturbances = DisturbanceGenerator::Philox;
};

class CudaBackend final : public RolloutBackend {
 public:
  /// Selects the device and checks it; a failure leaves the backend unusable and says why
  /// in status() (it never exits the process).
  explicit CudaBackend(CudaBackendSettings settings = {});
  ~CudaBackend() override;
  CudaBackend(const CudaBackend&) = delete;
  CudaBackend& operator=(const CudaBackend&) = delete;

  std::string name() const override { return "cuda"; }
  /// Whether construction succeeded.
  const BackendStatus& status() const;

  BackendStatus load(const SmcProblem& problem, const SmcSettings& settings, std::uint32_t update,
                     const std::vector<Control>& warm_controls,
                     const std::vector<unsigned char>& warm_mask) override;
  BackendStatus evaluate(int iteration, int samples) override;
  BackendStatus best(BestParticle& out) override;
  BackendStatus resample_and_perturb(int iteration) override;

  /// Copies of device state, for the equivalence tests.
  BackendStatus download_log_weights(std::vector<double>& out) const;
  BackendStatus download_controls(std::vector<Control>& out) const;
  /// Replaces every particle's controls (equivalence tests feed both backends the same).
  BackendStatus upload_controls(const std::vector<Control>& controls);
  /// Threads per block the rollout kernel launches with for the loaded problem (whole
  /// particles: what evaluate_block_size becomes); 0 before a load.
  int rollout_block_threads() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Whether a usable CUDA device `device` exists; when not, `why` says so (no driver, no
/// device, ordinal out of range).
bool cuda_device_available(int device, std::string& why);

/// Name and multiprocessor count of a device, for logs and benchmark tables.
std::string cuda_device_description(int device);

} // namespace tma::gpu
