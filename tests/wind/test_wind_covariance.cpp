// The covariance R between grid nodes (report eq. cov), its Cholesky factors Q-hat and Q,
// the AR(1) coefficient, and the start-up errors for bad settings.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/wind_covariance.hpp"
#include "core/wind_field.hpp"
#include "core/wind_grid.hpp"
#include "wind_test_settings.hpp"

namespace tma {
namespace {

std::string error_of(const WindSettings& s) {
  try {
    const WindField f(s, test::default_model());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

/// (L L^T)_ij of a row-major n x n lower triangle, in double.
double lower_product(const real* l, int n, int i, int j) {
  double sum = 0.0;
  for (int k = 0; k < n; ++k) sum += static_cast<double>(l[i * n + k]) * l[j * n + k];
  return sum;
}

TEST(WindCovariance, SigmaTableIsTheSpecDefaultLinearAndHeld) {
  const std::vector<SigmaPoint> t = WindCorrelationSettings{}.sigma_by_altitude;
  EXPECT_DOUBLE_EQ(wind_sigma_mps(t, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(wind_sigma_mps(t, 5000.0), 3.0);
  EXPECT_DOUBLE_EQ(wind_sigma_mps(t, 10000.0), 4.0);
  EXPECT_NEAR(wind_sigma_mps(t, 2500.0), 2.5, 1e-6);
  EXPECT_NEAR(wind_sigma_mps(t, 7500.0), 3.5, 1e-6);
  EXPECT_DOUBLE_EQ(wind_sigma_mps(t, -300.0), 2.0);
  EXPECT_DOUBLE_EQ(wind_sigma_mps(t, 12000.0), 4.0);
}

TEST(WindCovariance, Ar1CoefficientUsesOneOverLambdaUnlessTheTimeScaleIsSet) {
  WindCorrelationSettings c;  // lambda = 6e-6 per s, stored as a float
  EXPECT_NEAR(wind_ar1_coefficient(c, 10.0), std::exp(-10.0 * static_cast<double>(c.lambda_per_s)), 1e-12);
  EXPECT_NEAR(wind_ar1_coefficient(c, 10.0), std::exp(-10.0 * 6e-6), 1e-9);
  c.time_scale_s = 30.0f;
  EXPECT_NEAR(wind_ar1_coefficient(c, 10.0), std::exp(-1.0 / 3.0), 1e-12);
}

TEST(WindCovariance, EntriesFollowEquationCov) {
  WindCorrelationSettings c;
  c.beta_per_m = 1e-4f;
  c.gamma_per_m = 2e-4f;
  WindGridSettings gs;  // 2 x 2 x 2 over +-10 km, 0-5 km
  gs.half_width_m = 10000.0f;
  gs.z_max_m = 5000.0f;
  const WindGrid g = make_wind_grid(gs, 30000.0f);
  const std::vector<double> r = wind_covariance(c, g);
  const int n = wind_grid_size(g);
  const int a = wind_grid_index(g, 0, 0, 0);  // (-10, -10, 0) km, sigma 2
  const int b = wind_grid_index(g, 1, 1, 1);  // (10, 10, 5) km, sigma 3
  const int d = wind_grid_index(g, 1, 0, 0);  // (10, -10, 0) km
  const double diag = std::hypot(20000.0, 20000.0);
  EXPECT_NEAR(r[static_cast<std::size_t>(a * n + a)], 4.0, 1e-12);
  EXPECT_NEAR(r[static_cast<std::size_t>(b * n + b)], 9.0, 1e-12);
  EXPECT_NEAR(r[static_cast<std::size_t>(a * n + b)], 2.0 * 3.0 * std::exp(-1e-4 * diag) * std::exp(-1.0),
              1e-6);
  EXPECT_NEAR(r[static_cast<std::size_t>(a * n + d)], 4.0 * std::exp(-2.0), 1e-6);
  EXPECT_DOUBLE_EQ(r[static_cast<std::size_t>(a * n + b)], r[static_cast<std::size_t>(b * n + a)]);
}

TEST(WindCovariance, FactorsReproduceRAndOneMinusASquaredR) {
  for (const WindSettings& s : {WindSettings{}, test::short_scale_wind()}) {
    const WindField f(s, test::default_model());
    const WindModel m = f.view();
    ASSERT_EQ(m.kind, WindKind::Correlated);
    const int n = wind_grid_size(m.grid);
    const std::vector<double> r = wind_covariance(s.correlation, m.grid);
    const double a = wind_ar1_coefficient(s.correlation, test::default_model().dt_s);
    EXPECT_NEAR(m.a, a, 1e-7);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double rij = r[static_cast<std::size_t>(i * n + j)];
        // float storage: relative 1e-6 of the variances involved
        const double tol = 2e-6 * std::sqrt(r[static_cast<std::size_t>(i * n + i)] * r[static_cast<std::size_t>(j * n + j)]);
        EXPECT_NEAR(lower_product(m.q0, n, i, j), rij, tol) << i << "," << j;
        EXPECT_NEAR(lower_product(m.q, n, i, j), (1.0 - a * a) * rij, tol) << i << "," << j;
        if (j > i) {
          EXPECT_EQ(m.q0[i * n + j], 0.0f);  // lower triangular
          EXPECT_EQ(m.q[i * n + j], 0.0f);
        }
      }
    }
  }
}

TEST(WindCovariance, SigmaZeroAtSomeNodesGivesZeroRows) {
  // R is singular here (sigma(0) = 0), but the field is well defined: calm at the ground,
  // random aloft. Factoring the correlation matrix and scaling by sigma handles it.
  WindSettings s = test::short_scale_wind();
  s.correlation.sigma_by_altitude = {{0.0f, 0.0f}, {5000.0f, 3.0f}};
  const WindField f(s, test::default_model());
  const WindModel m = f.view();
  ASSERT_EQ(m.kind, WindKind::Correlated);
  const int n = wind_grid_size(m.grid);
  for (int i = 0; i < m.grid.nx * m.grid.ny; ++i) {  // the z = 0 level
    for (int j = 0; j < n; ++j) EXPECT_EQ(m.q0[i * n + j], 0.0f);
  }
  const int top = wind_grid_index(m.grid, 1, 1, 1);
  EXPECT_NEAR(lower_product(m.q0, n, top, top), 9.0, 1e-5);
}

TEST(WindCovariance, NotPositiveDefiniteFailsClearly) {
  WindSettings s;  // sigma > 0 everywhere
  s.correlation.beta_per_m = 0.0f;  // every node perfectly correlated with every other
  s.correlation.gamma_per_m = 0.0f;
  const std::string why = error_of(s);
  EXPECT_NE(why.find("not positive definite"), std::string::npos) << why;
  EXPECT_NE(why.find("beta_per_m = 0"), std::string::npos) << why;

  WindSettings flat;  // two levels at one height: two nodes at each place
  flat.grid.z_max_m = flat.grid.z_min_m;
  const std::string why_flat = error_of(flat);
  EXPECT_NE(why_flat.find("not positive definite"), std::string::npos) << why_flat;
}

TEST(WindCovariance, OutOfRangeSettingsNameTheKeyAndTheRange) {
  WindSettings big;
  big.grid.nx = 5;
  big.grid.ny = 5;
  big.grid.nz = 3;  // 75 nodes
  const std::string why_big = error_of(big);
  EXPECT_NE(why_big.find("wind.grid"), std::string::npos) << why_big;
  EXPECT_NE(why_big.find("[1, 64]"), std::string::npos) << why_big;

  WindSettings beta;
  beta.correlation.beta_per_m = -1e-6f;
  const std::string why_beta = error_of(beta);
  EXPECT_NE(why_beta.find("wind.correlation.beta_per_m"), std::string::npos) << why_beta;
  EXPECT_NE(why_beta.find("[0, 1]"), std::string::npos) << why_beta;

  WindSettings table;
  table.correlation.sigma_by_altitude = {{0.0f, 2.0f}, {5000.0f, 3.0f}, {4000.0f, 4.0f}};
  const std::string why_table = error_of(table);
  EXPECT_NE(why_table.find("wind.correlation.sigma_by_altitude[2].altitude_m"), std::string::npos) << why_table;
  EXPECT_NE(why_table.find("increasing"), std::string::npos) << why_table;

  WindSettings lambda;
  lambda.correlation.lambda_per_s = 0.0f;
  EXPECT_NE(error_of(lambda).find("wind.correlation.lambda_per_s"), std::string::npos);
  lambda.correlation.time_scale_s = 600.0f;  // G_t set: lambda no longer needed
  EXPECT_EQ(error_of(lambda), "");

  WindSettings nan_sigma;
  nan_sigma.iid_sigma_mps = std::nanf("");
  EXPECT_NE(error_of(nan_sigma).find("wind.iid_sigma_mps"), std::string::npos);
}

}  // namespace
}  // namespace tma
