#pragma once
/// @file rollout_kernel.cuh
/// @brief The rollout kernel: Algorithm 1's inner loop ("disturb" to "weighting"). One warp
/// per aircraft of a particle, its 32 lanes over 32 of the particle's SampleSchedule(J)
/// samples at a time, so a warp's lanes fly the same aircraft under the same controls and
/// take the same branches (arrival or departure terms, thrust segment, flow-field region);
/// they differ only in the wind. Each thread keeps one aircraft's state, sums and outcome in
/// registers (two for fleets wider than 32) and steps it with the CPU's rollout_aircraft_step,
/// taking the wind-free part of each step from the particle's air_track (computed once per
/// particle and aircraft by air_track_kernel) while the sample follows it.
/// The warps of a particle share, in shared memory:
/// - each sample's wind realisation: the warps draw its normals by counter, a Philox block
///   of two pairs at a time (wind_draw_quad: the numbers the CPU draws in turn), and update
///   its nodes' rows (wind_node_rows_from) from the block's copy of the factors, then every
///   aircraft interpolates it;
/// - the aircraft positions after each step, for the separation checks (report eq.
///   avoidance): aircraft i checks i + 1 .. i + n / 2 (mod n), so every pair is checked by
///   one of its aircraft (the pairs n / 2 apart, for even n, by both), and a loss raises a
///   flag for both aircraft: the losses the CPU finds by checking every pair. Of those it
///   checks only the pairs the update's culling kept (separation_culling.hpp), as the CPU.
/// The per-(particle, aircraft) log-weights and steps held are summed over the lanes by
/// shuffles.
#include <cuda_runtime.h>
#include <curand_kernel.h>

#include <cstdint>

#include "core/rollout.hpp"

namespace tma::gpu {

constexpr int kWarpLanes = 32;
constexpr unsigned kFullWarp = 0xffffffffu;

/// Largest block: any particle's warps fit in one (TMA_ROLLOUT_REGISTERS allows it).
constexpr int kMaxRolloutThreads = 1024;
/// Registers a rollout thread may use. 48 lets 4 blocks of 320 threads (N = 10) share a
/// multiprocessor instead of 3 at 64, and 2 blocks of 640 (N = 20 to 64) instead of 1.
/// One H100 run at 3052cb1 had 64 faster with the flyable formulation (364.0 against 371.5
/// ms per update); on an H200 with this kernel 64 was 1.10x slower on the report's
/// formulation at N = 10 and 1.5x slower at N = 20 (README, "The GPU backend"), so it stays
/// at 48. -DTMA_ROLLOUT_REGISTERS=... in the CUDA flags builds another count, to time it.
#ifndef TMA_ROLLOUT_REGISTERS
#define TMA_ROLLOUT_REGISTERS 48
#endif

/// How one particle's aircraft map onto warps.
struct RolloutLayout {
  int aircraft_per_thread;  ///< A: 1, or 2 for fleets wider than a warp
  int warps_per_particle;   ///< ceil(n / A)
  int particles_per_block;  ///< as many whole particles as the block size holds (at least 1)
  int threads_per_block;
  std::size_t shared_bytes;  ///< per block
  std::size_t particle_shared_bytes;  ///< of one particle
};

/// Floats of one sample's wind in shared memory: this step's normals or the realisation's
/// rows, plus three that the padded rows of the factors read past the last normal (kept at
/// zero), which also makes the stride odd so that the 32 samples of a warp fall in different
/// banks (wind_rows is even).
__host__ __device__ inline int wind_stride_floats(const WindModel& m) { return wind_rows(m) + 3; }

/// Aircraft i checks its separation from i + d (mod n) for d = 1 .. separation_reach(n):
/// every pair once, those n / 2 apart for even n twice (harmless: a loss only raises flags).
__host__ __device__ inline int separation_reach(int n) { return n / 2; }

/// Position slots of one particle: every aircraft slot, then a copy of the first
/// separation_reach(slots) of them, so that i + d needs no wrap in the checks.
__host__ __device__ inline int position_slots(int slots) { return slots + separation_reach(slots); }

/// Shared memory of one particle, in float4: positions [position slot][lane], the
/// separation-loss flags [aircraft slot][lane] (one word each), then two buffers of normals
/// (this step's, the next's) and the rows of each lane's sample.
__host__ __device__ inline int shared_float4_per_particle(const WindModel& m, int slots) {
  return position_slots(slots) * kWarpLanes + slots * kWarpLanes / 4 +
         (3 * kWarpLanes * wind_stride_floats(m) + 3) / 4;
}

/// Shared memory of the block's copy of the correlated field's factors, in float4: Q-hat
/// then Q, lower triangles whose rows are padded with zeros to four entries and start every
/// wind_padded_row_stride floats, so that a row's dot product runs in whole passes of four.
/// Every row update reads them, and from shared memory all 32 lanes of a warp read the same
/// word at once.
__host__ __device__ inline int shared_float4_for_factors(const WindModel& m) {
  if (m.kind != WindKind::Correlated) return 0;
  const int n = wind_grid_size(m.grid);
  return 2 * n * wind_padded_row_stride(n) / 4;
}

/// The layout for n aircraft with about `block_size` threads per block and at most
/// `max_shared_bytes` of shared memory per block; particles_per_block is 0 when not even one
/// particle fits (a wind grid too large for the device).
inline RolloutLayout rollout_layout(int n_aircraft, int block_size, const WindModel& wind,
                                    std::size_t max_shared_bytes) {
  RolloutLayout l{};
  l.aircraft_per_thread = n_aircraft > kWarpLanes ? 2 : 1;
  l.warps_per_particle = (n_aircraft + l.aircraft_per_thread - 1) / l.aircraft_per_thread;
  const int particle_threads = l.warps_per_particle * kWarpLanes;
  const int threads = block_size < kMaxRolloutThreads ? block_size : kMaxRolloutThreads;
  const int slots = l.warps_per_particle * l.aircraft_per_thread;
  const std::size_t particle_bytes = shared_float4_per_particle(wind, slots) * sizeof(float4);
  const int by_threads = threads / particle_threads > 1 ? threads / particle_threads : 1;
  const std::size_t factor_bytes = shared_float4_for_factors(wind) * sizeof(float4);
  const int by_shared =
      max_shared_bytes > factor_bytes ? static_cast<int>((max_shared_bytes - factor_bytes) / particle_bytes) : 0;
  l.particles_per_block = by_threads < by_shared ? by_threads : by_shared;
  l.threads_per_block = l.particles_per_block * particle_threads;
  l.shared_bytes = factor_bytes + static_cast<std::size_t>(l.particles_per_block) * particle_bytes;
  l.particle_shared_bytes = particle_bytes;
  return l;
}

/// A: aircraft per thread (RolloutLayout); Xorwow: the rollout disturbances come from cuRAND
/// XORWOW instead of the core engine's Philox (a separate kernel, so the default one keeps
/// its registers).
template <int A, bool Xorwow>
__global__ void __maxnreg__(TMA_ROLLOUT_REGISTERS)
    rollout_kernel(ProblemView pv, RolloutLayout layout, const Control* controls, const ControlTrig* trig, const AirTrackStep* tracks,
                   int particles, std::uint64_t seed, std::uint32_t update, int iteration, int samples, double* log_w,
                   double* survival) {
  extern __shared__ float4 shared[];
  const int n = pv.n_aircraft, h = pv.model.horizon;
  const int warps = layout.warps_per_particle;
  const int particles_per_block = layout.particles_per_block;
  const int warp = threadIdx.x / kWarpLanes, lane = threadIdx.x % kWarpLanes;
  const int local = warp / warps;  // particle within the block
  const int slot = warp % warps;   // aircraft slot + a * warps
  const int rows = wind_rows(pv.wind);
  const int quads = wind_quads_per_step(pv.wind);
  const int stride = wind_stride_floats(pv.wind);
  // The factors' triangles, copied once per block (every row update reads them).
  real* const factors = reinterpret_cast<real*>(shared);
  const bool correlated = pv.wind.kind == WindKind::Correlated;
  const int n_grid = wind_grid_size(pv.wind.grid);
  const int row_stride = wind_padded_row_stride(n_grid);
  const int triangle = correlated ? n_grid * row_stride : 0;
  if (correlated) {  // read first after the first block barrier below
    for (int node = 0; node < n_grid; ++node) {
      const int at = node * row_stride;
      for (int j = threadIdx.x; j < wind_padded_row_length(node); j += blockDim.x) {
        factors[at + j] = j <= node ? pv.wind.q0[node * n_grid + j] : 0.0f;
        factors[triangle + at + j] = j <= node ? pv.wind.q[node * n_grid + j] : 0.0f;
      }
    }
  }
  const real* const factor_first = factors;            // Q-hat
  const real* const factor_next = factors + triangle;  // Q
  float4* positions = shared + shared_float4_for_factors(pv.wind) +
                      local * shared_float4_per_particle(pv.wind, warps * A);
  unsigned* const lost_flags = reinterpret_cast<unsigned*>(positions + position_slots(warps * A) * kWarpLanes);
  real* wind = reinterpret_cast<real*>(lost_flags + warps * A * kWarpLanes) + lane * stride;
  real* const normals_even = wind;  // normals of even steps, then of odd ones (double buffer)
  real* const normals_odd = wind + kWarpLanes * stride;
  real* nodes = wind + 2 * kWarpLanes * stride;
  for (int j = rows; j < stride; ++j) {  // what the padded rows read past the normals
    normals_even[j] = 0.0f;
    normals_odd[j] = 0.0f;
  }
  const real* wind_u = rows > 0 ? nodes : nullptr;
  const real* wind_v = rows > 0 ? nodes + rows / 2 : nullptr;
  const SeparationMinima planning = planning_minima(pv.model.separation);
  // The flags start clear (read first after the first block barrier below); after that
  // every flag raised is cleared by its owner before the next check.
  for (int a = 0; a < A; ++a) lost_flags[(slot + a * warps) * kWarpLanes + lane] = 0u;
  const real dt = pv.model.dt_s;
  // The pairs each of this thread's aircraft checks (separation_partners.hpp): offsets d
  // of i + d with bit d - 1, the pairs cull_separation_pairs left; the same for every
  // particle and sample, and for the warp's lanes, which walk the set bits together.
  const int reach = separation_reach(n);
  std::uint64_t partners[A];
  for (int a = 0; a < A; ++a) {
    const int i = slot + a * warps;
    partners[a] = i < n ? partner_offsets(pv, i, reach) : 0u;
  }

  // Every thread of a block passes the same barriers: the loops below have block-uniform
  // bounds, and threads without work (a particle or sample past the end) only skip it.
  for (int first = blockIdx.x * particles_per_block; first < particles; first += gridDim.x * particles_per_block) {
    const int particle = first + local;
    const bool particle_valid = particle < particles;
    const Control* c = controls + static_cast<std::size_t>(particle_valid ? particle : 0) * n * h;
    const ControlTrig* ct = trig + static_cast<std::size_t>(particle_valid ? particle : 0) * n * h;
    const AirTrackStep* track = tracks + static_cast<std::size_t>(particle_valid ? particle : 0) * n * h;
    double lw[A];
    int held[A];
    int left_envelope[A];  // samples whose plan left the envelope (rollout.hpp sample_survival)
    for (int a = 0; a < A; ++a) {
      lw[a] = 0.0;
      held[a] = 0;
      left_envelope[a] = 0;
    }
    const int rounds = (samples + kWarpLanes - 1) / kWarpLanes;
    for (int round = 0; round < rounds; ++round) {
      const int sample = round * kWarpLanes + lane;
      const bool active = particle_valid && sample < samples;
      const RngStream rng(seed, RngPurpose::Disturbance, update, static_cast<std::uint32_t>(iteration),
                          static_cast<std::uint32_t>(particle), static_cast<std::uint32_t>(sample));
      // The XORWOW option: each thread draws its quads in turn from its own stream, seeded
      // by counter for its (particle, sample, warp) so that runs still replay.
      curandStateXORWOW_t xorwow_state;
      if (Xorwow && active) {
        const Philox4x32 key = RngStream(seed, RngPurpose::XorwowSeeds, update, static_cast<std::uint32_t>(iteration),
                                         static_cast<std::uint32_t>(particle), static_cast<std::uint32_t>(sample))
                                   .block(static_cast<std::uint32_t>(slot));
        curand_init((static_cast<unsigned long long>(key.v[0]) << 32) | key.v[1], 0ull, 0ull, &xorwow_state);
      }
      AircraftState s[A];
      TermSums sums[A];
      RolloutAircraft out[A];
      TrackFollower follow[A];
      bool mine[A], landed_before[A];
      for (int a = 0; a < A; ++a) {
        const int i = slot + a * warps;
        mine[a] = active && i < n;
        s[a] = mine[a] ? pv.tasks[i].initial : AircraftState{};
        sums[a] = TermSums{};
        out[a] = fresh_rollout_aircraft(h);
        landed_before[a] = false;
        follow[a].steps = track + (i < n ? i : 0) * h;
      }
      // Each predicted step k takes two block barriers: phase P(k) updates the realisation's
      // rows for step k, draws the normals of step k + 1 (double-buffered) and checks the
      // separation of step k - 1; phase Q(k) notes the separation losses of step k - 1,
      // then steps the aircraft and publishes positions. A loss found by aircraft i's check
      // sets the flag of both aircraft (lanes may write the same 1 at once); the owner reads
      // and clears its flag in Q. Checking step k - 1 after P's barrier rather than before
      // step k changes nothing a step reads, and feasible_steps keeps its order because
      // Q(k) notes step k - 1 before it steps to step k.
      bool checks[A];
      // Quads (wind_draw_quad) go to the last warps first: they update fewer rows.
      auto draw_normals = [&](int step) {
        if (!active || step >= h) return;
        real* into = step % 2 == 0 ? normals_even : normals_odd;
        const int pairs = wind_normals_per_step(pv.wind) / 2;
        for (int q = warps - 1 - slot; q < quads; q += warps) {
          if (!Xorwow) {
            wind_draw_quad(pv.wind, rng, step, q, into);
            continue;
          }
          const float2 first = curand_normal2(&xorwow_state);
          into[4 * q] = first.x;
          into[4 * q + 1] = first.y;
          if (2 * q + 1 < pairs) {
            const float2 second = curand_normal2(&xorwow_state);
            into[4 * q + 2] = second.x;
            into[4 * q + 3] = second.y;
          }
        }
      };
      auto pair_lost = [&](int a, int i, int d) {  // of aircraft i and i + d, in the lane's sample
        const float4 o = positions[(i + d) * kWarpLanes + lane];  // i + d < n + reach: no wrap
        AircraftState other;
        other.x_m = o.x;
        other.y_m = o.y;
        other.z_m = o.z;
        return (o.w != 0.0f) & !separated(planning, s[a], other);
      };
      // A loss's flag holds its severity, kSeparationLevels - separation_level (1 ..
      // kSeparationLevels; 0: none), the deepest of the step's losses of the aircraft: the
      // aircraft's own check and other aircraft's checks of it may write it at once.
      auto pair_severity = [&](int a, int i, int d) {  // of a pair that lost separation
        const float4 o = positions[(i + d) * kWarpLanes + lane];
        AircraftState other;
        other.x_m = o.x;
        other.y_m = o.y;
        other.z_m = o.z;
        return static_cast<unsigned>(kSeparationLevels - separation_level(planning, s[a], other));
      };
      auto check_separation = [&]() {
        for (int a = 0; a < A; ++a) {
          const int i = slot + a * warps;
          if (i >= n) continue;
          if (out[a].landed_step != 0) landed_before[a] = true;
          if (!checks[a]) continue;
          bool any = false;  // the common case: one predicate, no stores
          for (std::uint64_t m = partners[a]; m != 0u; m &= m - 1u) any |= pair_lost(a, i, __ffsll(static_cast<long long>(m)));
          if (any) {  // which pairs: flag both aircraft of each, with the loss's severity
            unsigned worst = 0u;
            for (std::uint64_t m = partners[a]; m != 0u; m &= m - 1u) {
              const int d = __ffsll(static_cast<long long>(m));
              if (!pair_lost(a, i, d)) continue;
              const unsigned severity = pair_severity(a, i, d);
              worst = severity > worst ? severity : worst;
              atomicMax(&lost_flags[(i + d < n ? i + d : i + d - n) * kWarpLanes + lane], severity);
            }
            atomicMax(&lost_flags[i * kWarpLanes + lane], worst);
          }
        }
      };
      auto note_separation = [&](int step) {  // after a barrier that follows check_separation
        for (int a = 0; a < A; ++a) {
          const int i = slot + a * warps;
          if (i >= n) continue;
          unsigned& flag = lost_flags[i * kWarpLanes + lane];
          if (flag == 0u) continue;
          if (mine[a]) note_separation_loss(out[a], step, kSeparationLevels - static_cast<int>(flag));
          flag = 0u;  // before the barrier that precedes the next check
        }
      };
      draw_normals(0);
      __syncthreads();
      for (int k = 0; k < h; ++k) {
        // P(k): the realisation for this step (rollout_sample's wind_step, spread over the
        // particle's warps), the next step's normals, the previous step's separation.
        if (active) {
          const real* factor = k == 0 ? factor_first : factor_next;
          // The longest rows (the last nodes') go to the first warps, which draw no quads.
          for (int node = rows / 2 - 1 - slot; node >= 0; node -= warps) {
            const real* row = correlated ? factor + node * row_stride : nullptr;
            real u = k == 0 ? 0.0f : nodes[node], v = k == 0 ? 0.0f : nodes[rows / 2 + node];
            wind_node_rows_from(pv.wind, k == 0, node, rows / 2, k % 2 == 0 ? normals_even : normals_odd, row,
                                wind_padded_row_length(node), u, v);
            nodes[node] = u;
            nodes[rows / 2 + node] = v;
          }
        }
        draw_normals(k + 1);
        if (k > 0) check_separation();  // of step k - 1: positions and flags as Q(k - 1) left them
        __syncthreads();
        // Q(k): the separation losses of step k - 1, then every aircraft's step in this
        // realisation.
        if (k > 0) note_separation(k - 1);
        const real t_s = pv.start_time_s + static_cast<real>(k) * dt;
        for (int a = 0; a < A; ++a) {
          const int i = slot + a * warps;
          if (mine[a]) {
            rollout_aircraft_step(pv, i, k, c, ct, wind_u, wind_v, t_s, landed_before[a], s[a], sums[a], out[a],
                                  &follow[a]);
          }
          checks[a] = mine[a] && checks_separation(landed_before[a], out[a]);
          if (i >= n) continue;  // slots past n hold the copies
          const float4 at = make_float4(s[a].x_m, s[a].y_m, s[a].z_m, checks[a] ? 1.0f : 0.0f);
          positions[i * kWarpLanes + lane] = at;
          if (i < reach) positions[(i + n) * kWarpLanes + lane] = at;  // the copy past n
        }
        __syncthreads();
      }
      check_separation();
      __syncthreads();
      note_separation(h - 1);
      for (int a = 0; a < A; ++a) {
        if (!mine[a]) continue;
        out[a].total = rollout_aircraft_costs(pv, slot + a * warps, sums[a]).total;
        held[a] += survival_steps(out[a]);  // the parts of rollout.hpp sample_survival, summed apart
        left_envelope[a] += has_left_envelope(out[a]) ? 1 : 0;
        lw[a] += sample_log_weight(out[a]);
      }
    }
    // Sum over the lanes (the samples) into lane 0.
    for (int a = 0; a < A; ++a) {
      double v = lw[a];
      int steps = held[a];
      int left = left_envelope[a];
      for (int offset = kWarpLanes / 2; offset > 0; offset /= 2) {
        v += __shfl_down_sync(kFullWarp, v, offset);
        steps += __shfl_down_sync(kFullWarp, steps, offset);
        left += __shfl_down_sync(kFullWarp, left, offset);
      }
      const int i = slot + a * warps;
      if (lane == 0 && particle_valid && i < n) {
        log_w[static_cast<std::size_t>(particle) * n + i] = v;
        survival[static_cast<std::size_t>(particle) * n + i] = survival_of(steps, left);
      }
    }
  }
}

}  // namespace tma::gpu
