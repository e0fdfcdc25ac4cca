#pragma once
/// @file backend_factory.hpp
/// @brief `backend: auto | cpu | cuda` (solver config): builds the RolloutBackend and says
/// why it chose it. `auto` takes CUDA when a device is present, else the CPU.
#include <memory>
#include <string>

#include "core/backend_request.hpp"
#include "core/rollout_backend.hpp"

namespace tma {

struct BackendChoice {
  std::unique_ptr<RolloutBackend> backend;  ///< null when the request cannot be met
  std::string name;                         ///< "cpu" or "cuda"
  std::string reason;                       ///< why this backend (or why none)
};

/// Whether this build has the CUDA backend.
bool built_with_cuda();

BackendChoice make_backend(const BackendRequest& request);

} // namespace tma
