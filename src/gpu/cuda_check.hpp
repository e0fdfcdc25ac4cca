#pragma once
/// @file cuda_check.hpp
/// @brief CUDA errors become statuses the caller can act on (fall back, flag), never
/// exit() (STYLE 7).
#include <cuda_runtime.h>

#include <string>

#include "core/rollout_backend.hpp"

namespace tma::gpu {

inline BackendStatus check(cudaError_t e, const char* what) {
  if (e == cudaSuccess) return BackendStatus::success();
  return BackendStatus::failure(std::string(what) + ": " + cudaGetErrorString(e));
}

} // namespace tma::gpu

/// Returns from the enclosing function with the status when it is a failure.
#define TMA_TRY(expr)                        \
  do {                                       \
    ::tma::BackendStatus tma_try_s = (expr); \
    if (!tma_try_s.ok) return tma_try_s;     \
  } while (0)
