// The plant's truth wind: one realisation that persists across plant steps (W(k+1) = a W(k)
// + Q v(k+1)), keyed by (seed, step) for replay, not a fresh draw each step.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <stdexcept>

#include "core/philox.hpp"
#include "core/wind_covariance.hpp"
#include "core/wind_disturbance.hpp"
#include "core/wind_field.hpp"
#include "core/wind_truth.hpp"
#include "wind_test_settings.hpp"

namespace tma {
namespace {

TEST(WindTruth, FirstStepIsTheStationaryDrawKeyedByStepZero) {
  const WindSettings s = test::short_scale_wind();
  WindTruth truth(s, test::default_model(), 42);
  truth.advance_to(0);
  const WindField f(s, test::default_model());
  RngStream rng(42, RngPurpose::PlantDisturbance, 0, 0, 0, 0);
  WindState st;
  wind_begin(f.view(), rng, st);
  const Wind expect = wind_at(f.view(), st, 1000.0f, -2000.0f, 3000.0f, 0.0f);
  EXPECT_EQ(truth.at(1000.0f, -2000.0f, 3000.0f).u_mps, expect.u_mps);
  EXPECT_EQ(truth.at(1000.0f, -2000.0f, 3000.0f).v_mps, expect.v_mps);
}

TEST(WindTruth, ReplaysBitForBitAndSkippingStepsIsTheSame) {
  const WindSettings s = test::short_scale_wind();
  WindTruth one_by_one(s, test::default_model(), 7);
  WindTruth jump(s, test::default_model(), 7);
  WindTruth other_seed(s, test::default_model(), 8);
  for (int k = 0; k <= 25; ++k) one_by_one.advance_to(k);
  jump.advance_to(25);
  other_seed.advance_to(25);
  EXPECT_EQ(jump.at(0.0f, 0.0f, 2000.0f).u_mps, one_by_one.at(0.0f, 0.0f, 2000.0f).u_mps);
  EXPECT_EQ(jump.at(0.0f, 0.0f, 2000.0f).v_mps, one_by_one.at(0.0f, 0.0f, 2000.0f).v_mps);
  EXPECT_NE(other_seed.at(0.0f, 0.0f, 2000.0f).u_mps, one_by_one.at(0.0f, 0.0f, 2000.0f).u_mps);
  EXPECT_THROW(jump.advance_to(24), std::logic_error);
}

TEST(WindTruth, PersistsAcrossStepsWithLagOneCorrelationA) {
  // One long run of the plant's realisation at a node: its lag-one autocorrelation is a
  // (a fresh draw per step would give 0). For an AR(1) series of length T the sample
  // lag-one autocorrelation has SE sqrt((1 - a^2) / T) (Bartlett), its variance estimate
  // SE sigma^2 sqrt(2 (1 + a^2) / ((1 - a^2) T)). Both must be within 5 SE.
  const WindSettings s = test::short_scale_wind();
  const ModelSettings model = test::default_model();
  const WindField f(s, model);
  const double a = f.view().a;
  const double var = wind_covariance(s.correlation, f.view().grid)[0];  // node 0 at z = 0
  const real x = -10000.0f, y = -10000.0f, z = 0.0f;  // node 0
  constexpr int kT = 20000;
  WindTruth truth(s, model, 3);
  double sum00 = 0, sum01 = 0, prev = 0;
  for (int k = 0; k < kT; ++k) {
    truth.advance_to(k);
    const double u = truth.at(x, y, z).u_mps;
    sum00 += u * u;
    if (k > 0) sum01 += u * prev;
    prev = u;
  }
  const double rho = sum01 / sum00;
  const double var_hat = sum00 / kT;
  const double z_rho = std::fabs(rho - a) / std::sqrt((1.0 - a * a) / kT);
  const double z_var = std::fabs(var_hat - var) / (var * std::sqrt(2.0 * (1.0 + a * a) / ((1.0 - a * a) * kT)));
  std::cout << "[wind truth] T = " << kT << " plant steps: lag-one autocorrelation " << rho << " vs a = " << a
            << " (|z| " << z_rho << "), variance " << var_hat << " vs R = " << var << " (|z| " << z_var << ")\n";
  EXPECT_LT(z_rho, 5.0);
  EXPECT_LT(z_var, 5.0);
}

TEST(WindTruth, CalmSettingsGiveTheNominalWind) {
  WindSettings s;
  s.kind = WindKind::None;
  s.nominal.u_mps = -6.0f;
  WindTruth truth(s, test::default_model(), 1);
  truth.advance_to(3);
  EXPECT_EQ(truth.at(5000.0f, 0.0f, 900.0f).u_mps, -6.0f);
  EXPECT_EQ(truth.at(5000.0f, 0.0f, 900.0f).v_mps, 0.0f);
}

}  // namespace
}  // namespace tma
