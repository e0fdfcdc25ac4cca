// Systematic (Kitagawa) resampling is unbiased: each particle's expected number of copies is
// L times its normalised weight, and its count never strays more than one from it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/philox.hpp"
#include "core/smc_kernels.hpp"

namespace tma {
namespace {

TEST(Resampling, SystematicIsUnbiasedAndLowVariance) {
  const int count = 40;
  std::mt19937 gen(11);
  std::vector<double> w(count);
  std::exponential_distribution<double> expo(1.0);
  double total = 0;
  for (int i = 0; i < count; ++i) {
    w[i] = i % 7 == 0 ? 0.0 : expo(gen);  // some zero weights
    total += w[i];
  }
  std::vector<double> cdf(count);
  double acc = 0;
  for (int i = 0; i < count; ++i) cdf[i] = (acc += w[i] / total);
  cdf.back() = 1.0;

  const int trials = 20000;
  std::vector<double> mean_copies(count, 0.0);
  for (int t = 0; t < trials; ++t) {
    RngStream rng(5, RngPurpose::Resampling, 0, static_cast<std::uint32_t>(t), 0, 0);
    const double u0 = rng.uniform();
    std::vector<int> copies(count, 0);
    for (int l = 0; l < count; ++l) ++copies[systematic_ancestor(cdf.data(), count, u0, l)];
    for (int i = 0; i < count; ++i) {
      const double expected = count * w[i] / total;
      ASSERT_LE(std::fabs(copies[i] - expected), 1.0 + 1e-9) << "particle " << i;
      if (w[i] == 0.0) {
        ASSERT_EQ(copies[i], 0);
      }
      mean_copies[i] += copies[i] / static_cast<double>(trials);
    }
  }
  // Each count is the expectation plus a fraction in (-1, 1): standard deviation <= 0.5, so
  // the mean over 20,000 trials is within 4 sigma = 4 * 0.5 / sqrt(20000) = 0.014.
  for (int i = 0; i < count; ++i) {
    EXPECT_NEAR(mean_copies[i], count * w[i] / total, 0.015) << "particle " << i;
  }
}

TEST(Random, PhiloxMatchesPublishedKnownAnswer) {
  // Random123 known-answer test for philox4x32_10: counter and key all ones... uses the
  // zero vector: ctr = {0,0,0,0}, key = {0,0} -> {6627e8d5, e169c58d, bc57ac4c, 9b00dbd8}.
  const Philox4x32 r = philox4x32_10(Philox4x32{{0, 0, 0, 0}}, 0, 0);
  EXPECT_EQ(r.v[0], 0x6627e8d5u);
  EXPECT_EQ(r.v[1], 0xe169c58du);
  EXPECT_EQ(r.v[2], 0xbc57ac4cu);
  EXPECT_EQ(r.v[3], 0x9b00dbd8u);
  // pi digits vector: ctr = {243f6a88, 85a308d3, 13198a2e, 03707344}, key = {a4093822, 299f31d0}
  const Philox4x32 p = philox4x32_10(Philox4x32{{0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u}},
                                     0xa4093822u, 0x299f31d0u);
  EXPECT_EQ(p.v[0], 0xd16cfe09u);
  EXPECT_EQ(p.v[1], 0x94fdccebu);
  EXPECT_EQ(p.v[2], 0x5001e420u);
  EXPECT_EQ(p.v[3], 0x24126ea1u);
}

TEST(Random, NormalsHaveUnitVarianceAndStreamsDiffer) {
  RngStream a(1, RngPurpose::Disturbance, 0, 1, 2, 3);
  RngStream b(1, RngPurpose::Disturbance, 0, 1, 2, 4);
  double sum = 0, sum2 = 0;
  int same = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = a.normal();
    sum += x;
    sum2 += x * x;
    same += (b.normal() == x);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.015);
  EXPECT_LT(same, 5);
}

// The GPU perturbs each (particle, aircraft) in its own thread, starting its particle's
// stream at the aircraft's first normal: skip_normals(count) then gives the sequence's values
// from `count` on, at every offset within Philox's blocks of two pairs (odd counts, the
// middle of a block, block boundaries).
TEST(Random, SkippedStreamContinuesTheSequenceFromAnyCount) {
  RngStream sequential(3, RngPurpose::Perturbation, 2, 9, 41, 0);
  std::vector<real> values;
  for (int j = 0; j < 40; ++j) values.push_back(sequential.normal());
  for (int count = 0; count < 20; ++count) {
    RngStream skipped(3, RngPurpose::Perturbation, 2, 9, 41, 0);
    skipped.skip_normals(static_cast<std::uint32_t>(count));
    for (int j = count; j < count + 20; ++j) ASSERT_EQ(skipped.normal(), values[static_cast<std::size_t>(j)]) << count;
  }
}

}  // namespace
}  // namespace tma
