// The OpenAP loader against the shared data: the A320 equals the built-in record, and two
// more types load with plausible values (every type: test_openap_real_types.cpp).
#include <gtest/gtest.h>

#include "adapters/performance/openap_loader.hpp"
#include "core/drag.hpp"
#include "core/fuel_flow.hpp"
#include "core/performance.hpp"
#include "core/thrust.hpp"
#include "openap_test_data.hpp"

namespace tma::performance {
namespace {

using testing::openap_dir;

OpenapType load(const std::string& type) {
  const OpenapFolder folder(openap_dir());
  return load_openap_type(folder, type);
}

TEST(PerformanceOpenapLoader, A320MatchesBuiltInFieldByField) {
  const OpenapType t = load("a320");
  ASSERT_TRUE(t.complete) << t.missing;
  const PerformanceParams& p = t.params;
  const PerformanceParams b = a320_performance();
  EXPECT_FLOAT_EQ(p.mtow_kg, b.mtow_kg);
  EXPECT_FLOAT_EQ(p.oew_kg, b.oew_kg);
  EXPECT_FLOAT_EQ(p.fuel_capacity_l, b.fuel_capacity_l);
  EXPECT_FLOAT_EQ(p.wing_area_m2, b.wing_area_m2);
  EXPECT_FLOAT_EQ(p.wing_span_m, b.wing_span_m);
  EXPECT_FLOAT_EQ(p.cd0, b.cd0);
  EXPECT_FLOAT_EQ(p.k, b.k);
  EXPECT_FLOAT_EQ(p.cd0_gear, b.cd0_gear);
  EXPECT_FLOAT_EQ(p.flap_lambda_f, b.flap_lambda_f);
  EXPECT_FLOAT_EQ(p.flap_cf_c, b.flap_cf_c);
  EXPECT_FLOAT_EQ(p.flap_sf_s, b.flap_sf_s);
  EXPECT_EQ(p.rear_engines, b.rear_engines);
  EXPECT_EQ(p.engine_count, b.engine_count);
  EXPECT_FLOAT_EQ(p.engine_max_thrust_n, b.engine_max_thrust_n);
  EXPECT_FLOAT_EQ(p.bypass_ratio, b.bypass_ratio);
  EXPECT_FLOAT_EQ(p.engine_cruise_thrust_n, b.engine_cruise_thrust_n);
  EXPECT_FLOAT_EQ(p.cruise_mach, b.cruise_mach);
  EXPECT_FLOAT_EQ(p.cruise_alt_m, b.cruise_alt_m);
  EXPECT_FLOAT_EQ(p.fuel_c1, b.fuel_c1);
  EXPECT_FLOAT_EQ(p.fuel_c2, b.fuel_c2);
  EXPECT_FLOAT_EQ(p.fuel_c3, b.fuel_c3);
  EXPECT_FLOAT_EQ(p.fuel_scale, b.fuel_scale);
  EXPECT_NEAR(p.fuel_scale, 1.030, 0.001);
  EXPECT_FLOAT_EQ(p.cd0_approach, b.cd0_approach);
  EXPECT_FLOAT_EQ(p.k_approach, b.k_approach);
  EXPECT_FLOAT_EQ(p.vcas_ref_mps, b.vcas_ref_mps);
  EXPECT_FLOAT_EQ(p.p_cruise_pa, b.p_cruise_pa);
  EXPECT_EQ(p.surrogate, b.surrogate);
  EXPECT_FALSE(p.surrogate);
}

// Cruise fuel flow (kg/s, all engines) in level flight, clean.
real level_fuel_flow(const PerformanceParams& p, real mass_kg, real tas_mps, real h_m) {
  const real drag = drag_n(p, AeroConfig::Clean, mass_kg, tas_mps, h_m, 0.0f, 0.0f);
  return fuel_flow_kgps(p, drag);
}

TEST(PerformanceOpenapLoader, B738LoadsWithPlausibleValues) {
  const OpenapType t = load("B738");
  ASSERT_TRUE(t.complete) << t.missing;
  const PerformanceParams& p = t.params;
  EXPECT_TRUE(validate_performance(p).empty()) << validate_performance(p);
  EXPECT_FLOAT_EQ(p.mtow_kg, 79000);  // aircraft/b738.yml
  EXPECT_FLOAT_EQ(p.oew_kg, 41400);
  EXPECT_FLOAT_EQ(p.fuel_capacity_l, 26000);
  EXPECT_EQ(p.engine_count, 2);
  EXPECT_FLOAT_EQ(p.engine_max_thrust_n, 116990);  // CFM56-7B26
  EXPECT_FLOAT_EQ(p.bypass_ratio, 5.1f);
  EXPECT_FLOAT_EQ(p.engine_cruise_thrust_n, 24376);  // engines.csv has a cruise point
  EXPECT_FLOAT_EQ(p.cruise_mach, 0.8f);
  EXPECT_FLOAT_EQ(p.cd0, 0.019f);  // dragpolar/b738.yml
  EXPECT_FLOAT_EQ(p.k, 0.042f);
  EXPECT_NEAR(p.fuel_scale, 1.221 / 1.213, 1e-5);  // CFM56-7B26 over CFM56-7B26E
  EXPECT_GT(p.cd0_approach, p.cd0);
  EXPECT_LT(p.k_approach, p.k);
  const real ff = level_fuel_flow(p, 65000.0f, 230.0f, 10668.0f);  // FL350, M 0.78
  EXPECT_GT(ff, 0.55f);
  EXPECT_LT(ff, 1.0f);
  const ThrustLimits lim = thrust_limits(p, 80.0f, 0.0f);
  EXPECT_GT(lim.max_n, 1.0e5f);
  EXPECT_GT(lim.idle_n, 0.0f);
  EXPECT_LT(lim.idle_n, 0.2f * lim.max_n);
}

TEST(PerformanceOpenapLoader, E190LoadsWithPlausibleValues) {
  const OpenapType t = load("e190");
  ASSERT_TRUE(t.complete) << t.missing;
  const PerformanceParams& p = t.params;
  EXPECT_TRUE(validate_performance(p).empty()) << validate_performance(p);
  EXPECT_FLOAT_EQ(p.mtow_kg, 50300);
  EXPECT_FLOAT_EQ(p.oew_kg, 27753);
  EXPECT_FLOAT_EQ(p.engine_max_thrust_n, 77400);  // CF34-10E5
  // No cruise point in engines.csv: 0.2 Fmax + 890 N at the aircraft's cruise Mach.
  EXPECT_FLOAT_EQ(p.engine_cruise_thrust_n, 0.2f * 77400 + 890);
  EXPECT_FLOAT_EQ(p.cruise_mach, 0.78f);
  EXPECT_FLOAT_EQ(p.fuel_scale, 1.0f);  // default engine is the fit's engine
  EXPECT_FLOAT_EQ(p.cd0, 0.018f);
  EXPECT_FLOAT_EQ(p.k, 0.044f);
  EXPECT_FLOAT_EQ(p.cd0_gear, 0.016f);
  // A smaller jet burns less than the A320 in the same cruise.
  const real ff = level_fuel_flow(p, 42000.0f, 230.0f, 10668.0f);
  EXPECT_GT(ff, 0.35f);
  EXPECT_LT(ff, level_fuel_flow(a320_performance(), 65000.0f, 230.0f, 10668.0f));
}

TEST(PerformanceOpenapLoader, DragFallsBackToAircraftFile) {
  // CRJ9 has no dragpolar file; its aircraft file's drag block is used.
  const OpenapType t = load("CRJ9");
  ASSERT_TRUE(t.complete) << t.missing;
  EXPECT_FLOAT_EQ(t.params.cd0, 0.018f);
  EXPECT_FLOAT_EQ(t.params.k, 0.042f);
  EXPECT_FLOAT_EQ(t.params.cd0_gear, 0.017f);
  EXPECT_FLOAT_EQ(t.params.flap_cf_c, 0.150f);
}

TEST(PerformanceOpenapLoader, TypeWithoutFuelModelTakesDefaultRow) {
  // A20N has an aircraft file but no row in fuel_models.csv: OpenAP's default row (issue 16;
  // the scale is checked against the CSV in test_openap_real_types.cpp).
  const OpenapType t = load("A20N");
  ASSERT_TRUE(t.complete) << t.missing;
  EXPECT_EQ(t.fuel_source, FuelModelSource::DefaultRow);
  EXPECT_FALSE(t.params.surrogate);
  EXPECT_FLOAT_EQ(static_cast<float>(t.mtow_kg), 79000);
  EXPECT_FLOAT_EQ(t.params.fuel_scale, 0.8f);  // ff_to of PW1127G-JM, kg/s
}

TEST(PerformanceOpenapLoader, HandCheckA320Cruise) {
  // Data README: A320 at 60 t, 250 kt TAS, FL300, level flight: about 0.785 kg/s.
  const OpenapType t = load("A320");
  ASSERT_TRUE(t.complete);
  const real ff = level_fuel_flow(t.params, 60000.0f, 250.0f * kKtToMps, 300.0f * 100.0f * kFtToM);
  EXPECT_NEAR(ff, 0.785f, 0.005f);
  EXPECT_NEAR(level_fuel_flow(a320_performance(), 60000.0f, 250.0f * kKtToMps, 9144.0f), 0.785f, 0.005f);
}

} // namespace
} // namespace tma::performance
