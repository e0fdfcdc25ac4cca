#pragma once
/// @file philox.hpp
/// @brief Counter-based Philox4x32-10 generator (Salmon et al., SC'11), host-device, so a
/// run replays exactly and the CPU and GPU draw the same numbers (ARCHITECTURE decision 4).
#include <cmath>
#include <cstdint>

#include "constants.hpp"
#include "hd.hpp"

namespace tma {

struct Philox4x32 {
  std::uint32_t v[4];
};

TMA_HD inline void philox_mulhilo(std::uint32_t a, std::uint32_t b, std::uint32_t& hi,
                                  std::uint32_t& lo) {
  const std::uint64_t p = static_cast<std::uint64_t>(a) * static_cast<std::uint64_t>(b);
  hi = static_cast<std::uint32_t>(p >> 32);
  lo = static_cast<std::uint32_t>(p);
}

/// Ten rounds of Philox4x32 on counter c with key k.
TMA_HD inline Philox4x32 philox4x32_10(Philox4x32 c, std::uint32_t k0, std::uint32_t k1) {
  constexpr std::uint32_t kM0 = 0xD2511F53u, kM1 = 0xCD9E8D57u;
  constexpr std::uint32_t kW0 = 0x9E3779B9u, kW1 = 0xBB67AE85u;
  for (int round = 0; round < 10; ++round) {
    std::uint32_t hi0, lo0, hi1, lo1;
    philox_mulhilo(kM0, c.v[0], hi0, lo0);
    philox_mulhilo(kM1, c.v[2], hi1, lo1);
    c = Philox4x32{{hi1 ^ c.v[1] ^ k0, lo1, hi0 ^ c.v[3] ^ k1, lo0}};
    k0 += kW0;
    k1 += kW1;
  }
  return c;
}

/// What a stream of random numbers is for; part of the counter so streams never overlap.
enum class RngPurpose : std::uint32_t {
  InitialControls = 1,
  Disturbance = 2,
  Perturbation = 3,
  Resampling = 4,
  PlantDisturbance = 5,
  /// Seeds of the GPU's optional cuRAND XORWOW disturbance streams, one per (particle,
  /// sample, warp of the particle); not the CPU's numbers.
  XorwowSeeds = 6,
  /// The winds a chosen plan is scored in afterwards (plan_quality.hpp), none of which
  /// the optimiser saw.
  PlanEvaluation = 7,
  /// The winds FinalSelection::Composed compares its two candidates in (final_selection.hpp).
  FinalSelection = 8,
};

/// Uniform in the open interval (0, 1) from the top 24 of 32 random bits.
TMA_HD inline real uniform_from_bits(std::uint32_t bits) {
  return (static_cast<real>(bits >> 8) + 0.5f) * (1.0f / 16777216.0f);
}

/// Box-Muller: two independent standard normals from two uniforms in (0, 1).
TMA_HD inline void box_muller(real u1, real u2, real& first, real& second) {
  const real r = std::sqrt(-2.0f * std::log(u1));
  const real a = kTwoPi * u2;
  first = r * std::cos(a);
  second = r * std::sin(a);
}

/// A stream keyed by (seed, purpose, update, iteration, particle, sample). Draws come in
/// blocks of four; the block index is the stream's own counter.
class RngStream {
 public:
  TMA_HD RngStream(std::uint64_t seed, RngPurpose purpose, std::uint32_t update,
                   std::uint32_t iteration, std::uint32_t particle, std::uint32_t sample)
      : k0_(static_cast<std::uint32_t>(seed)), k1_(static_cast<std::uint32_t>(seed >> 32)) {
    base_[0] = particle;
    base_[1] = (iteration << 16) ^ (sample & 0xFFFFu);
    base_[2] = (static_cast<std::uint32_t>(purpose) << 24) ^ (update & 0xFFFFFFu);
  }

  /// Next 32 random bits.
  TMA_HD std::uint32_t next_u32() {
    if (used_ == 4) refill();
    return buf_.v[used_++];
  }

  /// Uniform in the open interval (0, 1), 24 bits.
  TMA_HD real uniform() { return uniform_from_bits(next_u32()); }

  /// Standard normal by Box-Muller; the second value of each pair is kept for the next call.
  TMA_HD real normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const real u1 = uniform();
    const real u2 = uniform();
    real first;
    box_muller(u1, u2, first, spare_);
    has_spare_ = true;
    return first;
  }

  /// Pair p (0-based) of the values normal() returns on a fresh stream that draws nothing
  /// else (values 2p and 2p + 1), computed directly from the counter: pair p takes words
  /// 2 (p % 2) and 2 (p % 2) + 1 of block p / 2. The GPU's lanes share one realisation this
  /// way, each drawing its own part of the sequence, with the very numbers the CPU draws in
  /// turn.
  TMA_HD void normal_pair_at(std::uint32_t pair, real& first, real& second) const {
    const Philox4x32 b = block(pair / 2);
    const bool odd = pair % 2 != 0;  // selects, not b.v[2 * (pair % 2)]: that would put b in memory on the GPU
    box_muller(uniform_from_bits(odd ? b.v[2] : b.v[0]), uniform_from_bits(odd ? b.v[3] : b.v[1]), first, second);
  }

  /// Pairs 2i and 2i + 1 at once (values 4i to 4i + 3 of normal() on a fresh stream, into
  /// out[0..3]): all four words of block i, where normal_pair_at uses two of them.
  TMA_HD void normal_quad_at(std::uint32_t i, real* out) const {
    const Philox4x32 b = block(i);
    real n0, n1, n2, n3;  // in registers, then stored: `out` may be shared memory
    box_muller(uniform_from_bits(b.v[0]), uniform_from_bits(b.v[1]), n0, n1);
    box_muller(uniform_from_bits(b.v[2]), uniform_from_bits(b.v[3]), n2, n3);
    out[0] = n0;
    out[1] = n1;
    out[2] = n2;
    out[3] = n3;
  }

  /// On a fresh stream that draws only normals: skips the first `count`, so that the next
  /// normal() returns value `count` of the sequence (the GPU's threads each take one
  /// aircraft's part of a particle's perturbation stream this way).
  TMA_HD void skip_normals(std::uint32_t count) {
    const std::uint32_t words = 2 * (count / 2);  // each pair takes two words
    block_ = words / 4;
    used_ = 4;
    if (words % 4 != 0) {  // the pair starts halfway through a block
      refill();
      used_ = 2;
    }
    if (count % 2 != 0) static_cast<void>(normal());  // keeps the pair's second value
  }

  /// Block i of the stream: four 32-bit words.
  TMA_HD Philox4x32 block(std::uint32_t i) const {
    return philox4x32_10(Philox4x32{{i, base_[0], base_[1], base_[2]}}, k0_, k1_);
  }

 private:
  TMA_HD void refill() {
    buf_ = block(block_++);
    used_ = 0;
  }

  std::uint32_t k0_, k1_;
  std::uint32_t base_[3];
  std::uint32_t block_ = 0;
  Philox4x32 buf_{{0, 0, 0, 0}};
  int used_ = 4;
  real spare_ = 0;
  bool has_spare_ = false;
};

} // namespace tma
