// Sampled fields against the model: over many realisations the sample covariance between
// grid nodes matches R, the lag-one covariance matches a R (so the lag-one autocorrelation
// is a), u and v are uncorrelated, and interpolated winds have the covariance the weights
// give.
//
// Tolerance. With N independent realisations of zero-mean jointly Gaussian X, Y (variances
// sx2, sy2, covariance c), the estimate (1/N) sum X Y has mean c and variance
// (sx2 sy2 + c^2) / N (Isserlis). Each estimate is turned into z = (estimate - c) / SE and
// every |z| must stay below 5: one such test fails by chance with probability 6e-7, the
// ~2,400 distinct ones of this file together (union bound) with less than 2e-3. The seeds
// are fixed, so a pass is stable.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "core/philox.hpp"
#include "core/wind_covariance.hpp"
#include "core/wind_disturbance.hpp"
#include "core/wind_field.hpp"
#include "wind_test_settings.hpp"

namespace tma {
namespace {

constexpr int kRealisations = 20000;
constexpr int kSteps = 4;
constexpr double kMaxZ = 5.0;

/// Node values of every realisation at every step: [step][realisation][node].
struct Samples {
  int n = 0;
  std::vector<std::vector<std::vector<double>>> u, v;
};

Samples sample(const WindModel& m, std::uint64_t seed) {
  Samples s;
  s.n = wind_grid_size(m.grid);
  s.u.assign(kSteps, std::vector<std::vector<double>>(kRealisations));
  s.v = s.u;
  for (int r = 0; r < kRealisations; ++r) {
    RngStream rng(seed, RngPurpose::Disturbance, 0, 0, static_cast<std::uint32_t>(r), 0);
    WindState st;
    for (int k = 0; k < kSteps; ++k) {
      if (k == 0) wind_begin(m, rng, st);
      else wind_advance(m, rng, st);
      s.u[k][r].assign(st.u_mps, st.u_mps + s.n);
      s.v[k][r].assign(st.v_mps, st.v_mps + s.n);
    }
  }
  return s;
}

/// (1/N) sum_r x[r][i] y[r][j].
double moment(const std::vector<std::vector<double>>& x, const std::vector<std::vector<double>>& y, int i, int j) {
  double sum = 0.0;
  for (std::size_t r = 0; r < x.size(); ++r) sum += x[r][static_cast<std::size_t>(i)] * y[r][static_cast<std::size_t>(j)];
  return sum / static_cast<double>(x.size());
}

/// Largest |z| over all node pairs of E[x_i y_j] = expected(i, j), where x has covariance
/// R and y has covariance R, as for every pair compared here.
template <class Expected>
double max_z(const std::vector<std::vector<double>>& x, const std::vector<std::vector<double>>& y,
             const std::vector<double>& r, int n, Expected expected) {
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double c = expected(i, j);
      const double var = (r[static_cast<std::size_t>(i * n + i)] * r[static_cast<std::size_t>(j * n + j)] + c * c) /
                         static_cast<double>(x.size());
      worst = std::max(worst, std::fabs(moment(x, y, i, j) - c) / std::sqrt(var));
    }
  }
  return worst;
}

struct Case {
  const char* name;
  WindSettings settings;
};

class WindStatistics : public ::testing::TestWithParam<int> {
 protected:
  static Case wind_case(int which) {
    if (which == 0) return {"short scales (G_t 30 s, beta 1e-4 /m, 3x3x2)", test::short_scale_wind()};
    return {"report defaults (2x2x2 over the TMA)", WindSettings{}};
  }
};

TEST_P(WindStatistics, CovarianceLagAndCrossCovarianceMatchTheModel) {
  const Case c = wind_case(GetParam());
  const WindField field(c.settings, test::default_model());
  const WindModel m = field.view();
  ASSERT_EQ(m.kind, WindKind::Correlated);
  const int n = wind_grid_size(m.grid);
  const std::vector<double> r = wind_covariance(c.settings.correlation, m.grid);
  const double a = m.a;
  const Samples s = sample(m, 17);
  auto rij = [&](int i, int j) { return r[static_cast<std::size_t>(i * n + j)]; };

  // Zero mean: SE of a node's sample mean is sqrt(R_ii / N).
  double z_mean = 0.0;
  for (int i = 0; i < n; ++i) {
    const double se = std::sqrt(rij(i, i) / kRealisations);
    double su = 0.0, sv = 0.0;
    for (int k = 0; k < kRealisations; ++k) {
      su += s.u[0][static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
      sv += s.v[0][static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
    }
    z_mean = std::max({z_mean, std::fabs(su / kRealisations) / se, std::fabs(sv / kRealisations) / se});
  }
  // W(0) = Q-hat v(0) ~ N(0, R), and the AR(1) keeps N(0, R) at every later step.
  const double z_cov0 = std::max(max_z(s.u[0], s.u[0], r, n, rij), max_z(s.v[0], s.v[0], r, n, rij));
  const double z_covk = std::max(max_z(s.u[kSteps - 1], s.u[kSteps - 1], r, n, rij),
                                 max_z(s.v[kSteps - 1], s.v[kSteps - 1], r, n, rij));
  // E[W(k+1) W(k)^T] = a R.
  auto lag = [&](int i, int j) { return a * rij(i, j); };
  const double z_lag = std::max(max_z(s.u[1], s.u[0], r, n, lag), max_z(s.v[2], s.v[1], r, n, lag));
  // u and v independent: E[W_X W_Y^T] = 0, also across a step.
  auto zero = [](int, int) { return 0.0; };
  const double z_uv = std::max(max_z(s.u[0], s.v[0], r, n, zero), max_z(s.u[1], s.v[0], r, n, zero));

  // The lag-one autocorrelation of each node: SE of a sample correlation rho is
  // (1 - rho^2) / sqrt(N) to first order. Float rounding of a frozen field (a = 0.99994)
  // adds about 1e-7, hence the floor.
  const double se_rho = std::max((1.0 - a * a) / std::sqrt(static_cast<double>(kRealisations)), 2e-7);
  double worst_rho = 0.0, rho_node0 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double rho = moment(s.u[1], s.u[0], i, i) /
                       std::sqrt(moment(s.u[1], s.u[1], i, i) * moment(s.u[0], s.u[0], i, i));
    if (i == 0) rho_node0 = rho;
    worst_rho = std::max(worst_rho, std::fabs(rho - a) / se_rho);
  }
  std::cout << "[wind statistics] " << c.name << ": N = " << kRealisations << ", n = " << n
            << " nodes; max |z| mean " << z_mean << ", cov W(0) " << z_cov0 << ", cov W(" << kSteps - 1 << ") " << z_covk
            << ", lag-one cov " << z_lag << ", u-v cov " << z_uv << "; lag-one autocorrelation node 0 "
            << rho_node0 << " vs a = " << a << ", max |z| " << worst_rho << "\n";
  EXPECT_LT(z_mean, kMaxZ);
  EXPECT_LT(z_cov0, kMaxZ);
  EXPECT_LT(z_covk, kMaxZ);
  EXPECT_LT(z_lag, kMaxZ);
  EXPECT_LT(z_uv, kMaxZ);
  EXPECT_LT(worst_rho, kMaxZ);
}

INSTANTIATE_TEST_SUITE_P(Scales, WindStatistics, ::testing::Values(0, 1));

TEST(WindStatisticsInterpolated, AircraftSeeTheCovarianceOfTheirWeights) {
  // Two aircraft 7 km apart between nodes: Var and Cov of wind_at follow w_p^T R w_q.
  const WindSettings settings = test::short_scale_wind();
  const WindField field(settings, test::default_model());
  const WindModel m = field.view();
  const real p[3] = {-4000.0f, 2500.0f, 1200.0f}, q[3] = {3000.0f, 2500.0f, 1800.0f};
  const WindPosition pp{p[0], p[1], p[2]}, pq{q[0], q[1], q[2]};
  const double var_p = wind_error_covariance(settings.correlation, m.grid, pp, pp);
  const double var_q = wind_error_covariance(settings.correlation, m.grid, pq, pq);
  const double cov_pq = wind_error_covariance(settings.correlation, m.grid, pp, pq);
  double spp = 0, sqq = 0, spq = 0;
  for (int k = 0; k < kRealisations; ++k) {
    RngStream rng(23, RngPurpose::Disturbance, 0, 0, static_cast<std::uint32_t>(k), 0);
    WindState st;
    wind_begin(m, rng, st);
    const double up = wind_at(m, st, p[0], p[1], p[2], 0.0f).u_mps;
    const double uq = wind_at(m, st, q[0], q[1], q[2], 0.0f).u_mps;
    spp += up * up;
    sqq += uq * uq;
    spq += up * uq;
  }
  const double nr = kRealisations;
  const double z_p = std::fabs(spp / nr - var_p) / std::sqrt(2.0 * var_p * var_p / nr);
  const double z_q = std::fabs(sqq / nr - var_q) / std::sqrt(2.0 * var_q * var_q / nr);
  const double z_pq = std::fabs(spq / nr - cov_pq) / std::sqrt((var_p * var_q + cov_pq * cov_pq) / nr);
  std::cout << "[wind statistics] interpolated: var " << spp / nr << " vs " << var_p << ", " << sqq / nr << " vs "
            << var_q << ", cov " << spq / nr << " vs " << cov_pq << " (correlation " << cov_pq / std::sqrt(var_p * var_q)
            << "); max |z| " << std::max({z_p, z_q, z_pq}) << "\n";
  EXPECT_LT(z_p, kMaxZ);
  EXPECT_LT(z_q, kMaxZ);
  EXPECT_LT(z_pq, kMaxZ);
  EXPECT_GT(cov_pq / std::sqrt(var_p * var_q), 0.3);  // the test means something: correlated
}

}  // namespace
}  // namespace tma
