#include "backend_factory.hpp"

#include "core/cpu_backend.hpp"
#if defined(TMA_HAVE_CUDA)
#include "gpu/cuda_backend.hpp"
#endif

namespace tma {

bool built_with_cuda() {
#if defined(TMA_HAVE_CUDA)
  return true;
#else
  return false;
#endif
}

BackendChoice make_backend(const BackendRequest& r) {
  BackendChoice c;
  if (r.kind == "cpu") {
    c.backend = std::make_unique<CpuBackend>(r.cpu_threads);
    c.name = "cpu";
    c.reason = "requested";
    return c;
  }
  std::string why = "this build has no CUDA backend";
#if defined(TMA_HAVE_CUDA)
  if (gpu::cuda_device_available(r.cuda_device, why)) {
    auto cuda = std::make_unique<gpu::CudaBackend>(gpu::CudaBackendSettings{
        r.cuda_device, r.cuda_block_size,
        r.cuda_xorwow ? gpu::DisturbanceGenerator::Xorwow : gpu::DisturbanceGenerator::Philox});
    if (cuda->status().ok) {
      c.name = "cuda";
      c.reason = (r.kind == "cuda" ? "requested: " : "auto: ") + gpu::cuda_device_description(r.cuda_device);
      c.backend = std::move(cuda);
      return c;
    }
    why = cuda->status().reason;
  }
#endif
  if (r.kind == "cuda") {
    c.reason = "backend 'cuda' requested but unavailable: " + why;
    return c;
  }
  c.backend = std::make_unique<CpuBackend>(r.cpu_threads);
  c.name = "cpu";
  c.reason = "auto: " + why + "; using the CPU";
  return c;
}

} // namespace tma
