// Service config: the shipped file loads with the solver's interval and the airport's TMA;
// a misspelt key or a value out of range names the file, the key and what is allowed.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "adapters/config/config_error.hpp"
#include "service/service_config.hpp"

namespace tma::service {
namespace {

std::string source(const std::string& rel) { return std::string(TMA_SOURCE_DIR) + "/" + rel; }

TEST(ServiceConfig, TheShippedConfigLoads) {
  const ServiceConfig c = load_service_config(source("config/service/advisord.yaml"));
  EXPECT_EQ(c.clock.mode, ClockMode::Realtime);
  EXPECT_DOUBLE_EQ(c.interval_s(), 10.0);
  EXPECT_FLOAT_EQ(c.solver.model.tma_radius_m, 30000.0f);
  EXPECT_EQ(c.solver.name, "cpu");
  EXPECT_EQ(c.wind.kind, WindKind::Correlated);  // as config/scenarios/mixed.yaml
  EXPECT_EQ(c.dds.qos_file, source("config/service/qos.xml"));
  EXPECT_EQ(c.dds.topics.advisories, "tma/advisories");
  EXPECT_DOUBLE_EQ(c.picture.stale_after_s, 20.0);
  EXPECT_DOUBLE_EQ(c.picture.future_after_s, 20.0);
  EXPECT_DOUBLE_EQ(c.picture.coast_s, 40.0);
  EXPECT_EQ(c.picture.sources.max_aircraft, 200u);
  EXPECT_DOUBLE_EQ(c.picture.sources.new_ids_per_s, 0.5);
  EXPECT_DOUBLE_EQ(c.picture.sources.probation_s, 30.0);
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string base() {
  return "airport: " + source("config/airports/report_tma.yaml") + "\nsolver: " + source("config/service/test/solver.yaml") +
         "\ndds: {qos_file: " + source("config/service/qos.xml") + "}\n";
}

TEST(ServiceConfig, AMisspeltKeyNamesFileAndKey) {
  const std::string path = write_temp("svc_typo.yaml", base() + "clock: {rate: 2, budget_fracton: 0.5}\n");
  try {
    load_service_config(path);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("budget_fracton"), std::string::npos) << what;
  }
}

TEST(ServiceConfig, OutOfRangeAndInconsistentValuesAreRejected) {
  const std::string rate = write_temp("svc_rate.yaml", base() + "clock: {rate: 0}\n");
  EXPECT_THROW(load_service_config(rate), config::ConfigError);
  const std::string order = write_temp("svc_order.yaml", base() + "clock: {budget_fraction: 0.8, publish_fraction: 0.7}\n");
  try {
    load_service_config(order);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("clock.publish_fraction"), std::string::npos) << e.what();
  }
}

// Coasting shorter than the staleness limit would drop a track before it could coast.
TEST(ServiceConfig, CoastingBelowTheStalenessLimitNamesKeyAndRange) {
  const std::string path = write_temp("svc_coast.yaml", base() + "picture: {stale_after_s: 30, coast_s: 25}\n");
  try {
    load_service_config(path);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("picture.coast_s"), std::string::npos) << what;
    EXPECT_NE(what.find("30"), std::string::npos) << what;  // its lower bound, stale_after_s
  }
  const std::string recorded = write_temp("svc_coast_default.yaml", base() + "picture: {stale_after_s: 150}\n");
  EXPECT_DOUBLE_EQ(load_service_config(recorded).picture.coast_s, 170.0);  // two intervals more
}

TEST(ServiceConfig, SourceLimitsOutOfRangeNameFileKeyAndRange) {
  const std::string path = write_temp("svc_sources.yaml", base() + "picture: {sources: {max_aircraft: 0}}\n");
  try {
    load_service_config(path);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("picture.sources.max_aircraft"), std::string::npos) << what;
    EXPECT_NE(what.find("5000"), std::string::npos) << what;  // the allowed range
  }
  // Without the keys: the defaults, with probation and the clock's tolerances from the interval.
  const ServiceConfig c = load_service_config(write_temp("svc_defaults.yaml", base()));
  EXPECT_DOUBLE_EQ(c.picture.sources.probation_s, 30.0);
  EXPECT_EQ(c.picture.sources.burst_ids, 10u);
}

}  // namespace
}  // namespace tma::service
