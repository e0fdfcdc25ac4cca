// Tri-linear interpolation of the grid (report section "Wind Model"): exact at the nodes,
// linear along each axis, clamped to the boundary outside.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/wind_field.hpp"
#include "core/wind_grid.hpp"

namespace tma {
namespace {

/// 3 x 3 x 2 nodes at x, y in {-30, 0, 30} km and z in {0, 10} km: every coordinate is
/// exactly representable, so node positions computed from the grid are the nodes.
WindGrid test_grid() {
  WindGridSettings s;
  s.nx = 3;
  s.ny = 3;
  s.nz = 2;
  return make_wind_grid(s, 30000.0f);
}

struct NodeValues {
  std::vector<real> u, v;
};

NodeValues random_values(const WindGrid& g, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<float> d(-10.0f, 10.0f);
  NodeValues n;
  for (int i = 0; i < wind_grid_size(g); ++i) {
    n.u.push_back(d(gen));
    n.v.push_back(d(gen));
  }
  return n;
}

Wind interpolate(const WindGrid& g, const NodeValues& n, real x, real y, real z) {
  return wind_grid_interpolate(g, n.u.data(), n.v.data(), x, y, z);
}

TEST(WindGrid, DefaultSpansTheTmaSquareAndZeroToTenKm) {
  const WindGrid g = make_wind_grid(WindGridSettings{}, 30000.0f);
  EXPECT_EQ(wind_grid_size(g), 8);
  EXPECT_EQ(g.x0_m, -30000.0f);
  EXPECT_EQ(g.y0_m, -30000.0f);
  EXPECT_EQ(wind_grid_coord(g.x0_m, g.dx_m, 1), 30000.0f);
  EXPECT_EQ(wind_grid_coord(g.y0_m, g.dy_m, 1), 30000.0f);
  EXPECT_EQ(g.z0_m, 0.0f);
  EXPECT_EQ(wind_grid_coord(g.z0_m, g.dz_m, 1), 10000.0f);
}

TEST(WindGrid, ExactAtEveryNode) {
  const WindGrid g = test_grid();
  const NodeValues n = random_values(g, 7);
  for (int iz = 0; iz < g.nz; ++iz) {
    for (int iy = 0; iy < g.ny; ++iy) {
      for (int ix = 0; ix < g.nx; ++ix) {
        const int idx = wind_grid_index(g, ix, iy, iz);
        const Wind w = interpolate(g, n, wind_grid_coord(g.x0_m, g.dx_m, ix),
                                   wind_grid_coord(g.y0_m, g.dy_m, iy), wind_grid_coord(g.z0_m, g.dz_m, iz));
        EXPECT_EQ(w.u_mps, n.u[static_cast<std::size_t>(idx)]) << "node " << ix << "," << iy << "," << iz;
        EXPECT_EQ(w.v_mps, n.v[static_cast<std::size_t>(idx)]) << "node " << ix << "," << iy << "," << iz;
      }
    }
  }
}

TEST(WindGrid, LinearAlongEachAxisBetweenNodes) {
  const WindGrid g = test_grid();
  const NodeValues n = random_values(g, 11);
  auto value = [&](int ix, int iy, int iz) { return n.u[static_cast<std::size_t>(wind_grid_index(g, ix, iy, iz))]; };
  for (real t : {0.1f, 0.25f, 0.5f, 0.9f}) {
    // Along x from node (0, 1, 1) to (1, 1, 1), along y from (2, 0, 0) to (2, 1, 0), and
    // along z from (1, 2, 0) to (1, 2, 1): the other coordinates sit on nodes.
    EXPECT_NEAR(interpolate(g, n, -30000.0f + t * 30000.0f, 0.0f, 10000.0f).u_mps,
                (1 - t) * value(0, 1, 1) + t * value(1, 1, 1), 1e-5f);
    EXPECT_NEAR(interpolate(g, n, 30000.0f, -30000.0f + t * 30000.0f, 0.0f).u_mps,
                (1 - t) * value(2, 0, 0) + t * value(2, 1, 0), 1e-5f);
    EXPECT_NEAR(interpolate(g, n, 0.0f, 30000.0f, t * 10000.0f).u_mps,
                (1 - t) * value(1, 2, 0) + t * value(1, 2, 1), 1e-5f);
  }
}

TEST(WindGrid, ReproducesAnAffineFieldEverywhereInside) {
  // Tri-linear interpolation is exact for f = c + a x + b y + d z: a check of all eight
  // weights at once, away from the nodes.
  const WindGrid g = test_grid();
  auto f = [](real x, real y, real z) { return 1.5f + 2e-4f * x - 1e-4f * y + 3e-4f * z; };
  NodeValues n;
  for (int iz = 0; iz < g.nz; ++iz)
    for (int iy = 0; iy < g.ny; ++iy)
      for (int ix = 0; ix < g.nx; ++ix) {
        const real value = f(wind_grid_coord(g.x0_m, g.dx_m, ix), wind_grid_coord(g.y0_m, g.dy_m, iy),
                             wind_grid_coord(g.z0_m, g.dz_m, iz));
        n.u.push_back(value);
        n.v.push_back(-value);
      }
  std::mt19937 gen(3);
  std::uniform_real_distribution<float> xy(-30000.0f, 30000.0f), z(0.0f, 10000.0f);
  for (int k = 0; k < 200; ++k) {
    const real px = xy(gen), py = xy(gen), pz = z(gen);
    const Wind w = interpolate(g, n, px, py, pz);
    EXPECT_NEAR(w.u_mps, f(px, py, pz), 1e-4f);
    EXPECT_NEAR(w.v_mps, -f(px, py, pz), 1e-4f);
  }
}

TEST(WindGrid, ClampsOutsideToTheBoundary) {
  const WindGrid g = test_grid();
  const NodeValues n = random_values(g, 5);
  const Wind corner = interpolate(g, n, 30000.0f, -30000.0f, 10000.0f);
  const Wind beyond = interpolate(g, n, 80000.0f, -95000.0f, 14000.0f);
  EXPECT_EQ(beyond.u_mps, corner.u_mps);
  EXPECT_EQ(beyond.v_mps, corner.v_mps);
  // Outside along one axis only: the projection onto the face.
  const Wind face = interpolate(g, n, 12345.0f, 30000.0f, 2500.0f);
  const Wind out = interpolate(g, n, 12345.0f, 45000.0f, 2500.0f);
  EXPECT_EQ(out.u_mps, face.u_mps);
  const Wind below = interpolate(g, n, -7000.0f, 3000.0f, -500.0f);
  EXPECT_EQ(below.u_mps, interpolate(g, n, -7000.0f, 3000.0f, 0.0f).u_mps);
}

TEST(WindGrid, NonFinitePositionsStayInsideTheGrid) {
  // A diverged rollout can hand the wind a NaN or infinite position; the lookup must not
  // read outside the node arrays (found as a crash in a closed-loop run).
  const WindGrid g = test_grid();
  const NodeValues n = random_values(g, 13);
  const real nan = std::numeric_limits<real>::quiet_NaN();
  const real inf = std::numeric_limits<real>::infinity();
  for (real bad : {nan, inf, -inf}) {
    const GridStencil st = wind_grid_stencil(g, bad, bad, bad);
    for (int c = 0; c < 8; ++c) {
      EXPECT_GE(st.index[c], 0);
      EXPECT_LT(st.index[c], wind_grid_size(g));
    }
    EXPECT_TRUE(std::isfinite(interpolate(g, n, bad, 1000.0f, 2000.0f).u_mps));
  }
  EXPECT_EQ(interpolate(g, n, nan, -30000.0f, 0.0f).u_mps, interpolate(g, n, -30000.0f, -30000.0f, 0.0f).u_mps);
}

TEST(WindGrid, SingleNodeAxisIsConstantAlongIt) {
  WindGridSettings s;
  s.nx = 2;
  s.ny = 2;
  s.nz = 1;
  const WindGrid g = make_wind_grid(s, 30000.0f);
  EXPECT_EQ(g.dz_m, 0.0f);
  const NodeValues n = random_values(g, 9);
  const Wind low = interpolate(g, n, 1000.0f, -2000.0f, 0.0f);
  const Wind high = interpolate(g, n, 1000.0f, -2000.0f, 9000.0f);
  EXPECT_EQ(low.u_mps, high.u_mps);
  EXPECT_EQ(low.v_mps, high.v_mps);
}

}  // namespace
}  // namespace tma
