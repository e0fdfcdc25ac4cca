// Service config: the shipped file loads with the solver's interval and the airport's TMA;
// a misspelt key or a value out of range names the file, the key and what is allowed.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <string>

#include "adapters/config/config_error.hpp"
#include "adapters/dds/domain.hpp"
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
  // The Quick start runs everything on one machine (scripts/demo.sh: tma-plant --network
  // loopback); the tests' service too; shadow mode keeps the deployment's default, host.
  EXPECT_EQ(c.dds.network, "loopback");
  EXPECT_EQ(load_service_config(source("config/service/test/advisord.yaml")).dds.network, "loopback");
  EXPECT_EQ(load_service_config(source("config/service/shadow_ksfo.yaml")).dds.network, "host");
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

/// Loading `path` fails with a ConfigError whose message holds each of `parts` (the file,
/// the key path, the allowed range: what a user needs to mend it).
void expect_config_error(const std::string& path, std::initializer_list<std::string> parts) {
  try {
    load_service_config(path);
    ADD_FAILURE() << path << ": loaded without error";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    for (const std::string& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "no '" << p << "' in: " << what;
  }
}

// dds.network picks the participant profile of the two deployments (issue 17); a value
// outside them names the file, the key and the allowed values.
TEST(ServiceConfig, DdsNetworkChoosesTheParticipantProfileAndABadOneIsNamed) {
  const std::string airport = "airport: " + source("config/airports/report_tma.yaml") + "\nsolver: " +
                              source("config/service/test/solver.yaml") + "\n";
  const std::string qos = "qos_file: " + source("config/service/qos.xml");
  EXPECT_EQ(load_service_config(write_temp("svc_net_default.yaml", base())).dds.network, "host");
  const ServiceConfig lo = load_service_config(write_temp("svc_net_lo.yaml", airport + "dds: {" + qos + ", network: loopback}\n"));
  EXPECT_EQ(lo.dds.network, "loopback");
  EXPECT_EQ(dds::participant_profile_for_network(lo.dds.network), "tma_participant_loopback");
  EXPECT_EQ(dds::participant_profile_for_network("host"), "tma_participant");
  const std::string bad = write_temp("svc_net_bad.yaml", airport + "dds: {" + qos + ", network: lan}\n");
  expect_config_error(bad, {bad, "dds.network", "loopback", "host"});
}

TEST(ServiceConfig, AMisspeltKeyNamesFileAndKey) {
  const std::string path = write_temp("svc_typo.yaml", base() + "clock: {rate: 2, budget_fracton: 0.5}\n");
  expect_config_error(path, {path, "budget_fracton"});
}

TEST(ServiceConfig, OutOfRangeAndInconsistentValuesAreRejected) {
  const std::string rate = write_temp("svc_rate.yaml", base() + "clock: {rate: 0}\n");
  expect_config_error(rate, {rate, "clock.rate"});
  const std::string order = write_temp("svc_order.yaml", base() + "clock: {budget_fraction: 0.8, publish_fraction: 0.7}\n");
  expect_config_error(order, {"clock.publish_fraction"});
}

// Coasting shorter than the staleness limit would drop a track before it could coast.
TEST(ServiceConfig, CoastingBelowTheStalenessLimitNamesKeyAndRange) {
  const std::string path = write_temp("svc_coast.yaml", base() + "picture: {stale_after_s: 30, coast_s: 25}\n");
  expect_config_error(path, {"picture.coast_s", "30"});  // 30: its lower bound, stale_after_s
  const std::string recorded = write_temp("svc_coast_default.yaml", base() + "picture: {stale_after_s: 150}\n");
  EXPECT_DOUBLE_EQ(load_service_config(recorded).picture.coast_s, 170.0);  // two intervals more
  // Near the longest staleness limit the default stays inside coast_s's own range (it was
  // 3610 s, refused as out of range though the file never set it).
  const std::string longest = write_temp("svc_coast_longest.yaml", base() + "picture: {stale_after_s: 3590}\n");
  EXPECT_DOUBLE_EQ(load_service_config(longest).picture.coast_s, 3600.0);
}

TEST(ServiceConfig, SourceLimitsOutOfRangeNameFileKeyAndRange) {
  const std::string path = write_temp("svc_sources.yaml", base() + "picture: {sources: {max_aircraft: 0}}\n");
  expect_config_error(path, {path, "picture.sources.max_aircraft", "5000"});  // 5000: the allowed range
  // Without the keys: the defaults, with probation and the clock's tolerances from the interval.
  const ServiceConfig c = load_service_config(write_temp("svc_defaults.yaml", base()));
  EXPECT_DOUBLE_EQ(c.picture.sources.probation_s, 30.0);
  EXPECT_EQ(c.picture.sources.burst_ids, 10u);
}

}  // namespace
}  // namespace tma::service
