// The nominal (forecast) wind: constant, by altitude layer, by time; and with sigma = 0 the
// wind is exactly the nominal wind, with no Cholesky factor computed (SPEC E9).
#include <gtest/gtest.h>

#include <random>

#include "core/philox.hpp"
#include "core/wind_disturbance.hpp"
#include "core/wind_field.hpp"
#include "wind_test_settings.hpp"

namespace tma {
namespace {

Wind nominal(const WindSettings& s, real z_m, real t_s) {
  const WindField f(s, test::default_model());
  return wind_nominal_at(f.view().nominal, z_m, t_s);
}

TEST(WindNominal, ConstantEverywhereAndAlways) {
  WindSettings s;
  s.nominal.u_mps = -7.5f;
  s.nominal.v_mps = 3.25f;
  for (real z : {0.0f, 4000.0f, 11000.0f}) {
    for (real t : {-100.0f, 0.0f, 86400.0f}) {
      EXPECT_EQ(nominal(s, z, t).u_mps, -7.5f);
      EXPECT_EQ(nominal(s, z, t).v_mps, 3.25f);
    }
  }
}

TEST(WindNominal, LayersAreLinearInAltitudeAndHeldBeyond) {
  WindSettings s;
  s.nominal.kind = NominalKind::Layers;
  s.nominal.layers = {{0.0f, 2.0f, 0.0f}, {3000.0f, 8.0f, -3.0f}, {9000.0f, 20.0f, -9.0f}};
  EXPECT_EQ(nominal(s, 3000.0f, 0.0f).u_mps, 8.0f);  // exact at a layer
  EXPECT_EQ(nominal(s, 3000.0f, 0.0f).v_mps, -3.0f);
  EXPECT_NEAR(nominal(s, 1500.0f, 0.0f).u_mps, 5.0f, 1e-5f);
  EXPECT_NEAR(nominal(s, 6000.0f, 0.0f).u_mps, 14.0f, 1e-5f);
  EXPECT_NEAR(nominal(s, 6000.0f, 0.0f).v_mps, -6.0f, 1e-5f);
  EXPECT_EQ(nominal(s, -200.0f, 0.0f).u_mps, 2.0f);    // below the lowest layer
  EXPECT_EQ(nominal(s, 12000.0f, 0.0f).u_mps, 20.0f);  // above the highest
  EXPECT_EQ(nominal(s, 6000.0f, 0.0f).u_mps, nominal(s, 6000.0f, 5000.0f).u_mps);  // no time
}

TEST(WindNominal, ForecastsAreLinearInTimeAndHeldBeyond) {
  WindSettings s;
  s.nominal.kind = NominalKind::TimeSeries;
  s.nominal.forecasts = {{0.0f, 10.0f, 0.0f}, {1800.0f, 4.0f, 6.0f}, {3600.0f, 4.0f, 12.0f}};
  EXPECT_EQ(nominal(s, 0.0f, 1800.0f).u_mps, 4.0f);
  EXPECT_NEAR(nominal(s, 0.0f, 900.0f).u_mps, 7.0f, 1e-5f);
  EXPECT_NEAR(nominal(s, 0.0f, 900.0f).v_mps, 3.0f, 1e-5f);
  EXPECT_NEAR(nominal(s, 0.0f, 2700.0f).v_mps, 9.0f, 1e-5f);
  EXPECT_EQ(nominal(s, 0.0f, -60.0f).u_mps, 10.0f);
  EXPECT_EQ(nominal(s, 0.0f, 7200.0f).v_mps, 12.0f);
  EXPECT_EQ(nominal(s, 9000.0f, 900.0f).u_mps, nominal(s, 0.0f, 900.0f).u_mps);  // no altitude
}

TEST(WindNominal, ZeroSigmaGivesExactlyTheNominalWindWithoutCholesky) {
  WindSettings s = test::short_scale_wind();
  s.correlation.sigma_by_altitude = {{0.0f, 0.0f}, {10000.0f, 0.0f}};
  // A covariance that could not be factored at all: with sigma = 0 it must never be tried.
  s.correlation.beta_per_m = 0.0f;
  s.correlation.gamma_per_m = 0.0f;
  s.nominal.kind = NominalKind::Layers;
  s.nominal.layers = {{0.0f, 3.0f, -1.0f}, {8000.0f, 15.0f, 4.0f}};
  const WindField f(s, test::default_model());
  const WindModel m = f.view();
  EXPECT_EQ(m.kind, WindKind::None);
  EXPECT_EQ(m.q0, nullptr);
  EXPECT_EQ(m.q, nullptr);
  std::mt19937 gen(1);
  std::uniform_real_distribution<float> xy(-40000.0f, 40000.0f), z(0.0f, 12000.0f), t(0.0f, 3600.0f);
  for (std::uint32_t r = 0; r < 50; ++r) {
    RngStream rng(5, RngPurpose::Disturbance, 0, 0, r, 0);
    WindState st;
    wind_begin(m, rng, st);
    for (int k = 0; k < 4; ++k) {
      if (k > 0) wind_advance(m, rng, st);
      const real px = xy(gen), py = xy(gen), pz = z(gen), pt = t(gen);
      const Wind w = wind_at(m, st, px, py, pz, pt);
      const Wind nom = wind_nominal_at(m.nominal, pz, pt);
      EXPECT_EQ(w.u_mps, nom.u_mps);
      EXPECT_EQ(w.v_mps, nom.v_mps);
    }
  }
}

TEST(WindNominal, ZeroSigmaIidIsTheNominalWindToo) {
  WindSettings s;
  s.kind = WindKind::IidGaussian;
  s.iid_sigma_mps = 0.0f;
  s.nominal.u_mps = 4.0f;
  const WindField f(s, test::default_model());
  const WindModel m = f.view();
  EXPECT_EQ(m.kind, WindKind::None);
  RngStream rng(1, RngPurpose::Disturbance, 0, 0, 0, 0);
  WindState st;
  wind_begin(m, rng, st);
  EXPECT_EQ(wind_at(m, st, 0.0f, 0.0f, 1000.0f, 0.0f).u_mps, 4.0f);
  EXPECT_EQ(wind_at(m, st, 0.0f, 0.0f, 1000.0f, 0.0f).v_mps, 0.0f);
}

TEST(WindNominal, EmptySelectedTableIsRejected) {
  WindSettings s;
  s.nominal.kind = NominalKind::TimeSeries;
  try {
    const WindField f(s, test::default_model());
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wind.nominal.forecasts"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tma
