#include "backend_factory.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>

#include "gpu/backend_factory.hpp"

namespace tma::service {

std::unique_ptr<RolloutBackend> make_backend(const config::SolverConfig& solver) {
  BackendRequest request;
  request.kind = solver.backend;
  request.cuda_device = solver.cuda_device;
  request.cuda_block_size = solver.cuda_block_size;
  request.cuda_warps_per_sm = solver.cuda_warps_per_sm;
  request.cpu_threads = solver.smc.threads;
  BackendChoice choice = tma::make_backend(request);
  if (!choice.backend) throw std::runtime_error(choice.reason);
  spdlog::info("backend {}: {}", choice.name, choice.reason);
  return std::move(choice.backend);
}

} // namespace tma::service
