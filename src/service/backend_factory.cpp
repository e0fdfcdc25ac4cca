#include "backend_factory.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>

#include "gpu/backend_factory.hpp"

namespace tma::service {

std::unique_ptr<RolloutBackend> make_backend(const config::SolverConfig& solver) {
  BackendChoice choice = tma::make_backend(config::backend_request(solver));
  if (!choice.backend) throw std::runtime_error(choice.reason);
  spdlog::info("backend {}: {}", choice.name, choice.reason);
  return std::move(choice.backend);
}

} // namespace tma::service
