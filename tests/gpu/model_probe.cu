#include <cuda_runtime.h>

#include "model_probe_body.hpp"

namespace tma::gpu_test {

namespace {
__global__ void probe_kernel(PerformanceParams p, ModelSettings m, RunwayFrame f, const ProbeInput* in, int n,
                             ProbeOutput* out) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) out[i] = probe_one(p, m, f, in[i]);
}
}  // namespace

bool probe_device(const PerformanceParams& p, const ModelSettings& m, const RunwayFrame& f,
                  const std::vector<ProbeInput>& in, std::vector<ProbeOutput>& out, std::string& why) {
  ProbeInput* d_in = nullptr;
  ProbeOutput* d_out = nullptr;
  const int n = static_cast<int>(in.size());
  out.resize(in.size());
  cudaError_t e = cudaMalloc(reinterpret_cast<void**>(&d_in), in.size() * sizeof(ProbeInput));
  if (e == cudaSuccess) e = cudaMalloc(reinterpret_cast<void**>(&d_out), out.size() * sizeof(ProbeOutput));
  if (e == cudaSuccess) e = cudaMemcpy(d_in, in.data(), in.size() * sizeof(ProbeInput), cudaMemcpyHostToDevice);
  if (e == cudaSuccess) {
    probe_kernel<<<(n + 127) / 128, 128>>>(p, m, f, d_in, n, d_out);
    e = cudaGetLastError();
  }
  if (e == cudaSuccess) e = cudaMemcpy(out.data(), d_out, out.size() * sizeof(ProbeOutput), cudaMemcpyDeviceToHost);
  cudaFree(d_in);
  cudaFree(d_out);
  if (e != cudaSuccess) why = cudaGetErrorString(e);
  return e == cudaSuccess;
}

} // namespace tma::gpu_test
