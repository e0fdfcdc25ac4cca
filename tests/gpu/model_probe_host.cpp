#include "model_probe_body.hpp"

namespace tma::gpu_test {

ProbeOutput probe_host(const PerformanceParams& p, const ModelSettings& m, const RunwayFrame& f, const ProbeInput& in) {
  return probe_one(p, m, f, in);
}

} // namespace tma::gpu_test
