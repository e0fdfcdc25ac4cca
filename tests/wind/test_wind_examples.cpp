// The committed wind files in config/wind: each loads with the project's strict reader and
// builds a field, default.yaml is exactly the built-in defaults, and the others mean what
// their comments say.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "adapters/config/wind_config.hpp"
#include "core/wind_field.hpp"
#include "core/wind_nominal.hpp"

namespace tma {
namespace {

std::string example(const std::string& name) { return std::string(TMA_SOURCE_DIR) + "/config/wind/" + name; }

TEST(WindExamples, EveryCommittedFileLoadsAndBuildsAField) {
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(TMA_SOURCE_DIR) + "/config/wind")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const WindSettings s = config::load_wind_settings(e.path().string());
    const WindField f(s, ModelSettings{});
    EXPECT_EQ(f.view().kind, WindKind::Correlated);
    ++files;
  }
  EXPECT_GE(files, 4);
}

TEST(WindExamples, DefaultFileIsTheBuiltInDefaults) {
  const WindSettings f = config::load_wind_settings(example("default.yaml"));
  const WindSettings d;
  EXPECT_EQ(f.kind, d.kind);
  EXPECT_EQ(f.iid_sigma_mps, d.iid_sigma_mps);
  ASSERT_EQ(f.correlation.sigma_by_altitude.size(), d.correlation.sigma_by_altitude.size());
  for (std::size_t i = 0; i < d.correlation.sigma_by_altitude.size(); ++i) {
    EXPECT_EQ(f.correlation.sigma_by_altitude[i].altitude_m, d.correlation.sigma_by_altitude[i].altitude_m);
    EXPECT_EQ(f.correlation.sigma_by_altitude[i].sigma_mps, d.correlation.sigma_by_altitude[i].sigma_mps);
  }
  EXPECT_EQ(f.correlation.beta_per_m, d.correlation.beta_per_m);
  EXPECT_EQ(f.correlation.gamma_per_m, d.correlation.gamma_per_m);
  EXPECT_EQ(f.correlation.lambda_per_s, d.correlation.lambda_per_s);
  EXPECT_EQ(f.correlation.time_scale_s, d.correlation.time_scale_s);
  EXPECT_EQ(f.grid.nx, d.grid.nx);
  EXPECT_EQ(f.grid.ny, d.grid.ny);
  EXPECT_EQ(f.grid.nz, d.grid.nz);
  EXPECT_EQ(f.grid.half_width_m, d.grid.half_width_m);
  EXPECT_EQ(f.grid.z_min_m, d.grid.z_min_m);
  EXPECT_EQ(f.grid.z_max_m, d.grid.z_max_m);
  EXPECT_EQ(f.nominal.kind, d.nominal.kind);
  EXPECT_EQ(f.nominal.u_mps, d.nominal.u_mps);
  EXPECT_EQ(f.nominal.v_mps, d.nominal.v_mps);
}

TEST(WindExamples, ShortScalesAreShort) {
  const WindField f(config::load_wind_settings(example("short_scales.yaml")), ModelSettings{});
  EXPECT_NEAR(f.view().a, std::exp(-1.0 / 3.0), 1e-6);  // dt 10 s, G_t 30 s
  EXPECT_EQ(f.view().grid.dx_m, 10000.0f);
}

TEST(WindExamples, ForecastFilesCarryTheirNominalWind) {
  const WindField layers(config::load_wind_settings(example("westerly_layers.yaml")), ModelSettings{});
  EXPECT_NEAR(wind_nominal_at(layers.view().nominal, 1500.0f, 0.0f).u_mps, 8.5f, 1e-5f);
  const WindField day(config::load_wind_settings(example("forecast_day.yaml")), ModelSettings{});
  EXPECT_NEAR(wind_nominal_at(day.view().nominal, 0.0f, 2700.0f).u_mps, 8.25f, 1e-5f);
}

}  // namespace
}  // namespace tma
