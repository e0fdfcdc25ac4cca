#pragma once
/// @file backend_request.hpp
/// @brief What a solver profile asks of the rollout backend (`backend: auto | cpu | cuda`
/// and its options). Plain data in core, so that the config reader, which sits below the
/// GPU layer's users, needs nothing from src/gpu (issue 14: the one include that ran the
/// wrong way); gpu/backend_factory.hpp turns it into a backend.
#include <string>

namespace tma {

struct BackendRequest {
  std::string kind = "auto";  ///< auto | cpu | cuda
  int cuda_device = 0;
  int cuda_block_size = 128;
  bool cuda_xorwow = false;  ///< rollout disturbances from cuRAND XORWOW instead of Philox
  int cpu_threads = 0;
};

}  // namespace tma
