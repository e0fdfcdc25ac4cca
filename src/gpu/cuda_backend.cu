#include "cuda_backend.hpp"

#include <cuda_runtime.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "core/rollout.hpp"
#include "core/smc_kernels.hpp"
#include "cuda_check.hpp"
#include "rollout_kernel.cuh"

namespace tma::gpu {

namespace {

constexpr int kWarp = kWarpLanes;
constexpr int kScanThreads = 1024;

/// A typed device array that frees itself.
template <class T>
class DeviceArray {
 public:
  DeviceArray() = default;
  ~DeviceArray() { release(); }
  DeviceArray(const DeviceArray&) = delete;
  DeviceArray& operator=(const DeviceArray&) = delete;
  cudaError_t resize(std::size_t n) {
    if (n <= capacity_) {
      size_ = n;
      return cudaSuccess;
    }
    release();
    const cudaError_t e = cudaMalloc(reinterpret_cast<void**>(&ptr_), n * sizeof(T));
    if (e == cudaSuccess) capacity_ = size_ = n;
    return e;
  }
  T* get() const { return ptr_; }
  std::size_t size() const { return size_; }
  void swap(DeviceArray& o) {
    std::swap(ptr_, o.ptr_);
    std::swap(size_, o.size_);
    std::swap(capacity_, o.capacity_);
  }

 private:
  void release() {
    if (ptr_ != nullptr) cudaFree(ptr_);
    ptr_ = nullptr;
    capacity_ = size_ = 0;
  }
  T* ptr_ = nullptr;
  std::size_t size_ = 0, capacity_ = 0;
};

/// Algorithm 1 line "initial": uniform controls; warm-start particles take the previous
/// plan (exactly in particle 0, perturbed after). Same stream use as the CPU backend.
__global__ void init_controls_kernel(ProblemView pv, int particles, int warm_particles, int hold_controls,
                                     std::uint64_t seed, std::uint32_t update, PerturbationSigma sigma,
                                     const Control* warm, const unsigned char* warm_mask, Control* controls) {
  const int l = blockIdx.x * blockDim.x + threadIdx.x;
  if (l >= particles) return;
  const int n = pv.n_aircraft, h = pv.model.horizon;
  RngStream rng(seed, RngPurpose::InitialControls, update, 0, static_cast<std::uint32_t>(l), 0);
  Control* c = controls + static_cast<std::size_t>(l) * n * h;
  for (int i = 0; i < n; ++i) {
    const EnvelopeLimits phase = task_envelope(pv.model.envelope, pv.tasks[i]);
    for (int k = 0; k < h; ++k) {
      const int idx = i * h + k;
      const Control uniform = uniform_control(phase, rng);
      if (l < warm_particles && warm_mask[i] != 0) {
        c[idx] = l == 0 ? warm[idx] : perturb_control(phase, sigma, warm[idx], rng);
      } else {
        c[idx] = hold_controls != 0 && k > 0 ? c[idx - 1] : uniform;
      }
    }
    if (limits_control_changes(phase)) limit_plan_changes(phase, flown_control(pv.tasks[i]), c + i * h, h);
  }
}

/// control_trig and air_track of every (particle, aircraft), once per iteration: the
/// samples share them. The trigonometry is stored for the rollouts that leave the track.
__global__ void air_track_kernel(ProblemView pv, const Control* controls, int particles, ControlTrig* trig,
                                 AirTrackStep* tracks) {
  // Aircraft-major threads: a warp's 32 particles fly the same aircraft, so they take the
  // same branches (role, configuration, thrust segment).
  const int at = blockIdx.x * blockDim.x + threadIdx.x;
  const int n = pv.n_aircraft, h = pv.model.horizon;
  if (at >= particles * n) return;
  const int i = at / particles, particle = at % particles;
  const std::size_t base = static_cast<std::size_t>(particle) * n * h;
  const std::size_t own = base + static_cast<std::size_t>(i) * h;
  for (int k = 0; k < h; ++k) trig[own + k] = control_trig(controls[own + k]);
  air_track(pv, i, controls + base, trig + base, tracks + own);
}

/// One block finds the best particle by particle_rank (ties to the lowest index, as on
/// the CPU).
__global__ void best_particle_kernel(const double* log_w, const double* survival, int particles, int n,
                                     int* best_index) {
  __shared__ ParticleRank ranks[kScanThreads];
  __shared__ int idx[kScanThreads];
  ParticleRank r_best = worst_rank();
  int i_best = particles;
  for (int l = threadIdx.x; l < particles; l += blockDim.x) {
    const std::size_t at = static_cast<std::size_t>(l) * n;
    const ParticleRank r = particle_rank(log_w + at, survival + at, n);
    if (ranks_above(r, r_best)) {  // l rises, so a tie keeps the lower index
      r_best = r;
      i_best = l;
    }
  }
  ranks[threadIdx.x] = r_best;
  idx[threadIdx.x] = i_best;
  __syncthreads();
  for (int stride = blockDim.x / 2; stride > 0; stride /= 2) {
    if (threadIdx.x < stride) {
      const ParticleRank ro = ranks[threadIdx.x + stride];
      const int io = idx[threadIdx.x + stride];
      const bool tie = !ranks_above(ro, ranks[threadIdx.x]) && !ranks_above(ranks[threadIdx.x], ro);
      if (ranks_above(ro, ranks[threadIdx.x]) || (tie && io < idx[threadIdx.x])) {
        ranks[threadIdx.x] = ro;
        idx[threadIdx.x] = io;
      }
    }
    __syncthreads();
  }
  if (threadIdx.x == 0) *best_index = idx[0];
}

/// One block per aircraft: normalised cumulative weights over particles (the systematic
/// resampling CDF). Each thread scans a contiguous chunk; chunk totals are scanned in shared
/// memory. The weights are resampling_log_weight's: survival where no particle is feasible.
__global__ void cdf_kernel(const double* log_w, const double* survival, int particles, int n, int samples,
                           double gain_per_step, int horizon, double* cdf) {
  __shared__ double partial[kScanThreads];
  __shared__ double shared_max;
  const int i = blockIdx.x;
  const int t = threadIdx.x;
  const int chunk = (particles + blockDim.x - 1) / blockDim.x;
  const int begin = t * chunk;
  const int end = min(begin + chunk, particles);
  double m = -INFINITY;
  for (int l = begin; l < end; ++l) m = fmax(m, log_w[static_cast<std::size_t>(l) * n + i]);
  partial[t] = m;
  __syncthreads();
  for (int stride = blockDim.x / 2; stride > 0; stride /= 2) {
    if (t < stride) partial[t] = fmax(partial[t], partial[t + stride]);
    __syncthreads();
  }
  if (t == 0) shared_max = partial[0];
  __syncthreads();
  const bool any_feasible = shared_max != -INFINITY;
  double* c = cdf + static_cast<std::size_t>(i) * particles;
  m = -INFINITY;
  for (int l = begin; l < end; ++l) {
    const std::size_t at = static_cast<std::size_t>(l) * n + i;
    c[l] = resampling_log_weight(log_w[at], survival[at], samples, any_feasible, gain_per_step, horizon);
    m = fmax(m, c[l]);
  }
  __syncthreads();  // every thread has read shared_max
  partial[t] = m;
  __syncthreads();
  for (int stride = blockDim.x / 2; stride > 0; stride /= 2) {
    if (t < stride) partial[t] = fmax(partial[t], partial[t + stride]);
    __syncthreads();
  }
  const double max_key = partial[0];
  __syncthreads();
  double local = 0.0;
  for (int l = begin; l < end; ++l) {
    const double key = c[l];
    local += key == -INFINITY ? 0.0 : exp(key - max_key);
    c[l] = local;  // chunk-local prefix for now
  }
  __syncthreads();
  partial[t] = local;
  __syncthreads();
  // Inclusive scan of the chunk totals (Hillis-Steele; 1024 entries).
  for (int stride = 1; stride < blockDim.x; stride *= 2) {
    const double v = t >= stride ? partial[t - stride] : 0.0;
    __syncthreads();
    partial[t] += v;
    __syncthreads();
  }
  const double offset = t > 0 ? partial[t - 1] : 0.0;
  const double total = partial[blockDim.x - 1];
  for (int l = begin; l < end; ++l) c[l] = (c[l] + offset) / total;
  if (end == particles && begin < end) c[particles - 1] = 1.0;
}

/// Per particle: ancestors by systematic resampling, copy and perturb (Algorithm 1 lines
/// "resample" and "perturb"), with the CPU backend's streams.
__global__ void resample_perturb_kernel(ProblemView pv, int particles, std::uint64_t seed, std::uint32_t update,
                                        int iteration, PerturbationSigma sigma, const double* cdf,
                                        const Control* src, Control* dst) {
  // One thread per (particle, aircraft), aircraft-major: a warp searches one aircraft's CDF.
  // The CPU draws a particle's perturbations from one stream, aircraft after aircraft, three
  // normals a control; this thread starts at its aircraft's first (skip_normals).
  const int at = blockIdx.x * blockDim.x + threadIdx.x;
  const int n = pv.n_aircraft, h = pv.model.horizon;
  if (at >= particles * n) return;
  const int i = at / particles, l = at % particles;
  RngStream rng(seed, RngPurpose::Perturbation, update, static_cast<std::uint32_t>(iteration),
                static_cast<std::uint32_t>(l), 0);
  rng.skip_normals(static_cast<std::uint32_t>(kNormalsPerPerturbation * h * i));
  RngStream r(seed, RngPurpose::Resampling, update, static_cast<std::uint32_t>(iteration), 0,
              static_cast<std::uint32_t>(i));
  const int a = systematic_ancestor(cdf + static_cast<std::size_t>(i) * particles, particles, r.uniform(), l);
  const Control* from = src + static_cast<std::size_t>(a) * n * h + i * h;
  Control* to = dst + static_cast<std::size_t>(l) * n * h + i * h;
  const EnvelopeLimits phase = task_envelope(pv.model.envelope, pv.tasks[i]);
  perturb_plan(phase, sigma, flown_control(pv.tasks[i]), from, to, h, rng);
}

int blocks_for(int count, int threads) { return (count + threads - 1) / threads; }

/// The block size the device's occupancy calculator gives `kernel` (`fallback` if it fails).
template <typename Kernel>
int occupancy_block_size(Kernel kernel, int fallback) {
  int min_grid = 0, block = 0;
  return cudaOccupancyMaxPotentialBlockSize(&min_grid, &block, kernel) == cudaSuccess && block > 0 ? block : fallback;
}

}  // namespace

struct CudaBackend::Impl {
  CudaBackendSettings cfg;
  BackendStatus status;
  /// Block sizes of the per-particle kernels, each from the device's occupancy calculator
  /// for that kernel: one size for all launched air_track_kernel with resample_perturb's,
  /// more threads than its registers allow once the resampling kernel needed fewer.
  int init_threads = 128, air_track_threads = 128, resample_threads = 128;
  int sm_count = 1;
  std::size_t max_shared_bytes = 48 * 1024;  ///< per block, with the opt-in (device property)
  SmcSettings settings;
  std::uint32_t update = 0;
  int n = 0, h = 0;
  int last_iteration = 0, last_samples = 0;
  ProblemView view;  ///< pointers into the device arrays below
  DeviceArray<AircraftTask> tasks;
  DeviceArray<PerformanceParams> perf;
  DeviceArray<real> wind;
  DeviceArray<Control> controls, scratch, warm;
  DeviceArray<ControlTrig> trig;  ///< control_trig of controls
  DeviceArray<AirTrackStep> tracks;  ///< air_track of every particle's aircraft, laid out as controls
  DeviceArray<unsigned char> warm_mask;
  DeviceArray<double> log_w, survival, cdf;
  DeviceArray<int> best_index;

  BackendStatus select() const { return check(cudaSetDevice(cfg.device), "cudaSetDevice"); }
};

CudaBackend::CudaBackend(CudaBackendSettings settings) : impl_(std::make_unique<Impl>()) {
  impl_->cfg = settings;
  std::string why;
  if (!cuda_device_available(settings.device, why)) {
    impl_->status = BackendStatus::failure(why);
    return;
  }
  if (settings.evaluate_block_size < kWarp || settings.evaluate_block_size % kWarp != 0 ||
      settings.evaluate_block_size > 1024) {
    impl_->status = BackendStatus::failure("evaluate block size must be a multiple of 32 in [32, 1024]");
    return;
  }
  impl_->status = impl_->select();
  if (!impl_->status.ok) return;
  cudaDeviceProp prop{};
  if (cudaGetDeviceProperties(&prop, settings.device) == cudaSuccess) {
    impl_->sm_count = prop.multiProcessorCount;
    impl_->max_shared_bytes = prop.sharedMemPerBlockOptin;
  }
  impl_->init_threads = occupancy_block_size(init_controls_kernel, impl_->init_threads);
  impl_->air_track_threads = occupancy_block_size(air_track_kernel, impl_->air_track_threads);
  impl_->resample_threads = occupancy_block_size(resample_perturb_kernel, impl_->resample_threads);
}

CudaBackend::~CudaBackend() = default;

const BackendStatus& CudaBackend::status() const { return impl_->status; }

BackendStatus CudaBackend::load(const SmcProblem& problem, const SmcSettings& settings, std::uint32_t update,
                                const std::vector<Control>& warm_controls,
                                const std::vector<unsigned char>& warm_mask) {
  Impl& m = *impl_;
  if (!m.status.ok) return m.status;
  if (problem.n_aircraft() < 1 || problem.n_aircraft() > kMaxAircraft) {
    return BackendStatus::failure("aircraft count out of range [1, 64]");
  }
  if (problem.model.horizon < 1 || problem.model.horizon > kMaxHorizon) {
    return BackendStatus::failure("horizon out of range [1, 32]");
  }
  TMA_TRY(m.select());
  m.settings = settings;
  m.update = update;
  m.n = problem.n_aircraft();
  m.h = problem.model.horizon;
  const std::size_t particles = static_cast<std::size_t>(settings.particles);
  const std::size_t stride = static_cast<std::size_t>(m.n) * static_cast<std::size_t>(m.h);
  TMA_TRY(check(m.tasks.resize(problem.tasks.size()), "cudaMalloc tasks"));
  TMA_TRY(check(m.perf.resize(problem.perf.size()), "cudaMalloc perf"));
  const std::vector<real>& wind_storage = problem.wind.storage();
  TMA_TRY(check(m.wind.resize(wind_storage.size() > 0 ? wind_storage.size() : 1), "cudaMalloc wind"));
  TMA_TRY(check(m.controls.resize(particles * stride), "cudaMalloc controls"));
  TMA_TRY(check(m.scratch.resize(particles * stride), "cudaMalloc scratch"));
  TMA_TRY(check(m.trig.resize(particles * stride), "cudaMalloc control trig"));
  TMA_TRY(check(m.tracks.resize(particles * stride), "cudaMalloc air tracks"));
  TMA_TRY(check(m.warm.resize(stride), "cudaMalloc warm"));
  TMA_TRY(check(m.warm_mask.resize(static_cast<std::size_t>(m.n)), "cudaMalloc warm mask"));
  TMA_TRY(check(m.log_w.resize(particles * static_cast<std::size_t>(m.n)), "cudaMalloc log weights"));
  TMA_TRY(check(m.survival.resize(particles * static_cast<std::size_t>(m.n)), "cudaMalloc survival"));
  TMA_TRY(check(m.cdf.resize(particles * static_cast<std::size_t>(m.n)), "cudaMalloc cdf"));
  TMA_TRY(check(m.best_index.resize(1), "cudaMalloc best index"));
  TMA_TRY(check(cudaMemcpy(m.tasks.get(), problem.tasks.data(), problem.tasks.size() * sizeof(AircraftTask),
                           cudaMemcpyHostToDevice), "copy tasks"));
  TMA_TRY(check(cudaMemcpy(m.perf.get(), problem.perf.data(), problem.perf.size() * sizeof(PerformanceParams),
                           cudaMemcpyHostToDevice), "copy performance"));
  if (!wind_storage.empty()) {
    TMA_TRY(check(cudaMemcpy(m.wind.get(), wind_storage.data(), wind_storage.size() * sizeof(real),
                             cudaMemcpyHostToDevice), "copy wind"));
  }
  m.view = problem.view();
  m.view.tasks = m.tasks.get();
  m.view.perf = m.perf.get();
  m.view.wind = problem.wind.view_on(m.wind.get());

  const bool warm = settings.warm_start && warm_controls.size() == stride && warm_mask.size() == static_cast<std::size_t>(m.n);
  const int warm_particles = warm ? std::max(1, static_cast<int>(settings.warm_start_fraction * settings.particles)) : 0;
  std::vector<Control> w = warm ? warm_controls : std::vector<Control>(stride);
  std::vector<unsigned char> mask = warm ? warm_mask : std::vector<unsigned char>(static_cast<std::size_t>(m.n), 0);
  TMA_TRY(check(cudaMemcpy(m.warm.get(), w.data(), stride * sizeof(Control), cudaMemcpyHostToDevice), "copy warm"));
  TMA_TRY(check(cudaMemcpy(m.warm_mask.get(), mask.data(), mask.size(), cudaMemcpyHostToDevice), "copy warm mask"));
  const int tpb = m.init_threads;
  init_controls_kernel<<<blocks_for(settings.particles, tpb), tpb>>>(
      m.view, settings.particles, warm_particles, settings.hold_initial_controls ? 1 : 0, settings.seed, update, settings.perturbation, m.warm.get(),
      m.warm_mask.get(), m.controls.get());
  TMA_TRY(check(cudaGetLastError(), "init_controls_kernel"));
  m.last_iteration = 0;
  return BackendStatus::success();
}

namespace {

/// Launches rollout_kernel<A, Xorwow> with the layout's shared memory, raising the kernel's
/// limit first when it needs more than the default 48 KB.
template <int A, bool Xorwow>
BackendStatus launch_rollouts(int grid, const RolloutLayout& layout, const ProblemView& view,
                              const Control* controls, const ControlTrig* trig, const AirTrackStep* tracks,
                              int particles, std::uint64_t seed,
                              std::uint32_t update, int iteration, int samples, double* log_w, double* survival) {
  if (layout.shared_bytes > 48 * 1024) {
    TMA_TRY(check(cudaFuncSetAttribute(rollout_kernel<A, Xorwow>, cudaFuncAttributeMaxDynamicSharedMemorySize,
                                       static_cast<int>(layout.shared_bytes)),
                  "rollout kernel shared memory (wind grid or fleet too large for one block?)"));
  }
  rollout_kernel<A, Xorwow><<<grid, layout.threads_per_block, layout.shared_bytes>>>(
      view, layout, controls, trig, tracks, particles, seed, update, iteration, samples, log_w, survival);
  return check(cudaGetLastError(), "rollout_kernel launch");
}

/// launch_rollouts for the layout's aircraft per thread and the chosen generator.
template <typename... Args>
BackendStatus launch_rollouts_for(const RolloutLayout& layout, bool xorwow, int grid, Args... args) {
  if (layout.aircraft_per_thread == 1) {
    return xorwow ? launch_rollouts<1, true>(grid, layout, args...) : launch_rollouts<1, false>(grid, layout, args...);
  }
  return xorwow ? launch_rollouts<2, true>(grid, layout, args...) : launch_rollouts<2, false>(grid, layout, args...);
}

}  // namespace

BackendStatus CudaBackend::evaluate(int iteration, int samples) {
  Impl& m = *impl_;
  if (!m.status.ok) return m.status;
  const RolloutLayout layout = rollout_layout(m.n, m.cfg.evaluate_block_size, m.view.wind, m.max_shared_bytes);
  if (layout.particles_per_block < 1) {
    return BackendStatus::failure("rollout kernel: one particle's wind grid and positions need " +
                                  std::to_string(layout.particle_shared_bytes) + " B of shared memory, more than a " +
                                  "block of this device has (" + std::to_string(m.max_shared_bytes) + " B)");
  }
  const int grid = blocks_for(m.settings.particles, layout.particles_per_block);
  const int tpb = m.air_track_threads;
  const int tracks_count = m.settings.particles * m.n;
  air_track_kernel<<<blocks_for(tracks_count, tpb), tpb>>>(m.view, m.controls.get(), m.settings.particles,
                                                           m.trig.get(), m.tracks.get());
  TMA_TRY(check(cudaGetLastError(), "air_track_kernel launch"));
  const bool xorwow = m.cfg.disturbances == DisturbanceGenerator::Xorwow;
  TMA_TRY(launch_rollouts_for(layout, xorwow, grid, m.view, m.controls.get(), m.trig.get(), m.tracks.get(),
                              m.settings.particles, m.settings.seed, m.update, iteration, samples, m.log_w.get(),
                              m.survival.get()));
  m.last_iteration = iteration;
  m.last_samples = samples;
  // Waits for the rollouts (RolloutBackend::evaluate returns once the weights exist): the
  // optimiser's deadline check then reads the iteration's end, and a fault in the kernel
  // surfaces here as this iteration's status.
  return check(cudaDeviceSynchronize(), "rollout_kernel");
}

int CudaBackend::rollout_block_threads() const {
  const Impl& m = *impl_;
  if (m.n == 0) return 0;
  return rollout_layout(m.n, m.cfg.evaluate_block_size, m.view.wind, m.max_shared_bytes).threads_per_block;
}

BackendStatus CudaBackend::best(BestParticle& out) {
  Impl& m = *impl_;
  if (!m.status.ok) return m.status;
  if (m.last_iteration == 0) return BackendStatus::failure("no iteration evaluated");
  best_particle_kernel<<<1, kScanThreads>>>(m.log_w.get(), m.survival.get(), m.settings.particles, m.n,
                                            m.best_index.get());
  TMA_TRY(check(cudaGetLastError(), "best_particle_kernel launch"));
  int l = 0;
  TMA_TRY(check(cudaMemcpy(&l, m.best_index.get(), sizeof(int), cudaMemcpyDeviceToHost), "evaluate/best"));
  const std::size_t stride = static_cast<std::size_t>(m.n) * static_cast<std::size_t>(m.h);
  out.particle = l;
  out.iteration = m.last_iteration;
  out.samples = m.last_samples;
  out.controls.resize(stride);
  out.log_weight.resize(static_cast<std::size_t>(m.n));
  TMA_TRY(check(cudaMemcpy(out.controls.data(), m.controls.get() + static_cast<std::size_t>(l) * stride,
                           stride * sizeof(Control), cudaMemcpyDeviceToHost), "copy best controls"));
  TMA_TRY(check(cudaMemcpy(out.log_weight.data(), m.log_w.get() + static_cast<std::size_t>(l) * m.n,
                           static_cast<std::size_t>(m.n) * sizeof(double), cudaMemcpyDeviceToHost),
                "copy best log weights"));
  out.survival.resize(static_cast<std::size_t>(m.n));
  TMA_TRY(check(cudaMemcpy(out.survival.data(), m.survival.get() + static_cast<std::size_t>(l) * m.n,
                           static_cast<std::size_t>(m.n) * sizeof(double), cudaMemcpyDeviceToHost),
                "copy best survival"));
  out.failed_aircraft = 0;
  for (double v : out.log_weight) out.failed_aircraft += std::isinf(v) && v < 0;
  return BackendStatus::success();
}

BackendStatus CudaBackend::resample_and_perturb(int iteration) {
  Impl& m = *impl_;
  if (!m.status.ok) return m.status;
  cdf_kernel<<<m.n, kScanThreads>>>(m.log_w.get(), m.survival.get(), m.settings.particles, m.n, m.last_samples,
                                    m.settings.infeasible_survival_gain, m.h, m.cdf.get());
  TMA_TRY(check(cudaGetLastError(), "cdf_kernel launch"));
  const int tpb = m.resample_threads;
  resample_perturb_kernel<<<blocks_for(m.settings.particles * m.n, tpb), tpb>>>(
      m.view, m.settings.particles, m.settings.seed, m.update, iteration, m.settings.perturbation, m.cdf.get(),
      m.controls.get(), m.scratch.get());
  TMA_TRY(check(cudaGetLastError(), "resample_perturb_kernel launch"));
  m.controls.swap(m.scratch);
  return BackendStatus::success();
}

BackendStatus CudaBackend::download_log_weights(std::vector<double>& out) const {
  const Impl& m = *impl_;
  out.resize(m.log_w.size());
  return check(cudaMemcpy(out.data(), m.log_w.get(), out.size() * sizeof(double), cudaMemcpyDeviceToHost),
               "download log weights");
}

BackendStatus CudaBackend::download_controls(std::vector<Control>& out) const {
  const Impl& m = *impl_;
  out.resize(m.controls.size());
  return check(cudaMemcpy(out.data(), m.controls.get(), out.size() * sizeof(Control), cudaMemcpyDeviceToHost),
               "download controls");
}

BackendStatus CudaBackend::upload_controls(const std::vector<Control>& controls) {
  Impl& m = *impl_;
  if (controls.size() != m.controls.size()) return BackendStatus::failure("upload_controls: size mismatch");
  return check(cudaMemcpy(m.controls.get(), controls.data(), controls.size() * sizeof(Control), cudaMemcpyHostToDevice),
               "upload controls");
}

bool cuda_device_available(int device, std::string& why) {
  int count = 0;
  const cudaError_t e = cudaGetDeviceCount(&count);
  if (e == cudaErrorInsufficientDriver || e == cudaErrorNoDevice) {
    why = std::string("no usable GPU: ") + cudaGetErrorString(e);
    cudaGetLastError();
    return false;
  }
  if (e != cudaSuccess) {
    why = std::string("cudaGetDeviceCount failed: ") + cudaGetErrorString(e);
    cudaGetLastError();
    return false;
  }
  if (device < 0 || device >= count) {
    why = "CUDA device " + std::to_string(device) + " requested, " + std::to_string(count) + " present";
    return false;
  }
  return true;
}

std::string cuda_device_description(int device) {
  cudaDeviceProp p{};
  if (cudaGetDeviceProperties(&p, device) != cudaSuccess) return "unknown device";
  return std::string(p.name) + " (" + std::to_string(p.multiProcessorCount) + " SMs, cc " + std::to_string(p.major) +
         "." + std::to_string(p.minor) + ")";
}

} // namespace tma::gpu
