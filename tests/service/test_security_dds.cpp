// DDS-Security (issue 20 item 4): tma-advisord, tma-plant and in-process participants with
// the material scripts/dds-security.sh makes in a temp folder (domains 190-193). A secured
// service and a secured plant fly the short scenario and every aircraft is advised; a
// participant without a certificate, or with one from another CA, is never heard and reads
// nothing; a valid identity without the permission cannot publish states or read
// advisories; the configuration names what is wrong.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <thread>

#include <unistd.h>

#include "adapters/config/config_error.hpp"
#include "harness.hpp"
#include "service/service_config.hpp"

namespace tma::testing {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

constexpr auto kInterval = 500ms;  // config/service/test/advisord.yaml: 10 s at rate 20
const std::string kScenario = source_path("config/service/test/short_mixed.yaml");
const std::string kSolver = source_path("config/service/test/solver.yaml");

/// The material, made once per run: our CA ("good") and an unrelated one ("rogue").
struct Material {
  std::string good, rogue, why_not;
};

const Material& material() {
  static const Material m = [] {
    Material r;
    if (std::system("command -v openssl >/dev/null 2>&1") != 0) {
      r.why_not = "openssl is not installed (apt-get install openssl): no DDS-Security material can be made";
      return r;
    }
    const fs::path root = fs::path(::testing::TempDir()) / ("tma_security_" + std::to_string(::getpid()));
    fs::remove_all(root);
    r.good = (root / "good").string();
    r.rogue = (root / "rogue").string();
    const std::string script = source_path("scripts/dds-security.sh");
    const std::string make_good = script + " " + r.good + " >/dev/null 2>&1";
    const std::string make_rogue = "CA_NAME='rogue CA' " + script + " " + r.rogue + " >/dev/null 2>&1";
    if (std::system(make_good.c_str()) != 0 || std::system(make_rogue.c_str()) != 0) {
      r.why_not = "scripts/dds-security.sh failed";
    }
    return r;
  }();
  return m;
}

#define REQUIRE_MATERIAL()                                                    \
  do {                                                                        \
    if (!material().why_not.empty() && material().good.empty()) {             \
      GTEST_SKIP() << material().why_not;                                     \
    }                                                                         \
    ASSERT_TRUE(material().why_not.empty()) << material().why_not;            \
  } while (0)

/// A copy of config/service/test/advisord.yaml with absolute paths, and dds.security
/// pointing at `security_dir` (none: off).
std::string service_config(const std::string& name, const std::string& security_dir) {
  const std::string path = ::testing::TempDir() + name + ".yaml";
  std::ofstream f(path);
  f << "name: tma-advisord\n"
    << "airport: " << source_path("config/airports/report_tma.yaml") << "\n"
    << "solver: " << kSolver << "\n"
    << "wind: {kind: iid, iid_sigma_mps: 2.0}\n"
    << "clock: {mode: realtime, rate: 20, budget_fraction: 0.5, publish_fraction: 0.85, phase_fraction: 0.1}\n"
    << "dds:\n  domain: 0\n  qos_file: " << qos_file() << "\n  network: loopback\n";
  if (!security_dir.empty()) f << "  security: {enabled: true, dir: " << security_dir << "}\n";
  return path;
}

/// One in-process participant on the test network, secured with `security` (empty: open),
/// that may publish states (a source thread flying `aircraft` straight, one sample each per
/// interval) and may read advisories and status.
class Participant {
 public:
  Participant(int domain, const std::string& name, const dds::SecurityFiles& security) {
    dds::DomainSettings s;
    s.domain_id = domain;
    s.qos_file = qos_file();
    s.participant_profile = kTestParticipantProfile;
    s.participant_name = name;
    s.security = security;
    domain_ = std::make_unique<dds::Domain>(s);
  }
  ~Participant() {
    stop_ = true;
    if (source_.joinable()) source_.join();
    status_reader_.reset();
    advisory_reader_.reset();
    states_.reset();
    domain_.reset();
  }

  dds::Domain& domain() { return *domain_; }

  void read() {
    dds::ReaderHandlers<dds::AdvisoryMessage> ah;
    ah.on_sample = [this](dds::AdvisoryMessage&& a) { advisories.push(std::move(a)); };
    advisory_reader_ = std::make_unique<dds::Reader<dds::AdvisoryMessage>>(
        *domain_, "tma/advisories", dds::EndpointQos{"tma_advisories_recorder", std::nullopt}, ah);
    dds::ReaderHandlers<dds::StatusMessage> sh;
    sh.on_sample = [this](dds::StatusMessage&& m) { status.push(std::move(m)); };
    status_reader_ = std::make_unique<dds::Reader<dds::StatusMessage>>(
        *domain_, "tma/service_status", dds::EndpointQos{"tma_status_reader", std::nullopt}, sh);
  }

  void fly(std::vector<dds::StateMessage> aircraft) {
    states_ = std::make_unique<dds::Writer<dds::StateMessage>>(*domain_, "tma/aircraft_states",
                                                               dds::EndpointQos{"tma_states_writer", 0.5});
    source_ = std::thread([this, aircraft] {
      const auto start = Clock::now();
      for (int k = 0; !stop_; ++k) {
        for (const dds::StateMessage& first : aircraft) states_->write(straight_at_cycle(first, k));
        std::this_thread::sleep_until(start + kInterval * (k + 1));
      }
    });
  }

  int state_readers() const { return states_ ? states_->matched_readers() : 0; }
  int advisory_writers() const { return advisory_reader_ ? advisory_reader_->matched_writers() : 0; }
  std::set<std::string> advised_ids() const {
    std::set<std::string> ids;
    for (const dds::AdvisoryMessage& a : advisories.items()) ids.insert(a.id);
    return ids;
  }

  Inbox<dds::AdvisoryMessage> advisories;
  Inbox<dds::StatusMessage> status;

 private:
  std::unique_ptr<dds::Domain> domain_;
  std::unique_ptr<dds::Writer<dds::StateMessage>> states_;
  std::unique_ptr<dds::Reader<dds::AdvisoryMessage>> advisory_reader_;
  std::unique_ptr<dds::Reader<dds::StatusMessage>> status_reader_;
  std::atomic<bool> stop_{false};
  std::thread source_;
};

struct LockstepRun {
  std::optional<int> plant_rc;
  std::string plant_output, service_output;
  double wall_s = 0;
};

/// tma-advisord on `config` and tma-plant (with `plant_extra`) in lockstep on the short
/// scenario; the wall time is the plant's, from its start to its exit.
LockstepRun lockstep(int domain, const std::string& config, const std::string& tag,
                     const std::vector<std::string>& plant_extra) {
  LockstepRun r;
  auto advisord = start_advisord(domain, tag + "_advisord", {"--lockstep", "--solver", kSolver}, config);
  std::vector<std::string> extra{"--lockstep", "--quiet", "--solver", kSolver, "--step-timeout", "20"};
  extra.insert(extra.end(), plant_extra.begin(), plant_extra.end());
  const auto t0 = Clock::now();
  auto plant = start_plant(domain, kScenario, tag + "_plant", extra);
  r.plant_rc = plant->wait_for_exit(60s);
  r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  r.plant_output = plant->output();
  if (!r.plant_rc) {
    plant->signal(SIGKILL);
    (void)plant->wait_for_exit(5s);
  }
  advisord->signal(SIGTERM);
  (void)advisord->wait_for_exit(10s);
  r.service_output = advisord->output();
  return r;
}

/// The plant's lockstep round trip line: "p50 X ms, mean Y ms" (NaN when absent).
std::pair<double, double> round_trip_ms(const std::string& plant_output) {
  std::smatch m;
  if (!std::regex_search(plant_output, m, std::regex(R"(round trip .*: (\d+) steps, p50 ([0-9.]+) ms, mean ([0-9.]+) ms)"))) {
    return {std::nan(""), std::nan("")};
  }
  return {std::stod(m[2].str()), std::stod(m[3].str())};
}

// The permitted roles still work: a secured service and a secured plant fly the short mixed
// scenario in lockstep, and every aircraft is advised at every step (the plant stops with
// "did not all arrive" otherwise), all land or leave. The same run open, alternately, twice
// each, for the cost of security: the plant's per-step round trip (frame written to its
// advisories and status in) is printed, not asserted (a shared 2-core machine).
TEST(DdsSecurity, SecuredServiceAndPlantFlyTheScenarioAndEveryAircraftIsAdvised) {
  REQUIRE_MATERIAL();
  const std::string secured_config = service_config("sec_lockstep", material().good);
  const std::string open_config = service_config("open_lockstep", "");
  for (int round = 0; round < 2; ++round) {
    const LockstepRun secured = lockstep(190, secured_config, "sec_lockstep", {"--security", material().good});
    ASSERT_TRUE(secured.plant_rc) << secured.plant_output << "\n--- tma-advisord ---\n" << secured.service_output;
    EXPECT_EQ(*secured.plant_rc, 0) << secured.plant_output << "\n--- tma-advisord ---\n" << secured.service_output;
    EXPECT_EQ(secured.plant_output.find("did not all arrive"), std::string::npos) << secured.plant_output;
    EXPECT_NE(secured.plant_output.find("total: 2 landed, 2 exited, 0 failed"), std::string::npos)
        << secured.plant_output;
    EXPECT_NE(secured.plant_output.find("DDS-Security on"), std::string::npos) << secured.plant_output;
    EXPECT_NE(secured.service_output.find("DDS-Security on"), std::string::npos) << secured.service_output;

    const LockstepRun open = lockstep(191, open_config, "open_lockstep", {});
    ASSERT_TRUE(open.plant_rc) << open.plant_output;
    EXPECT_NE(open.plant_output.find("total: 2 landed, 2 exited, 0 failed"), std::string::npos) << open.plant_output;
    const auto [sec_p50, sec_mean] = round_trip_ms(secured.plant_output);
    const auto [open_p50, open_mean] = round_trip_ms(open.plant_output);
    EXPECT_FALSE(std::isnan(sec_p50)) << secured.plant_output;
    std::printf("[ lockstep short_mixed, round %d ] round trip per step: secured p50 %.2f ms mean %.2f ms, "
                "open p50 %.2f ms mean %.2f ms; plant start to exit: secured %.2f s, open %.2f s\n",
                round + 1, sec_p50, sec_mean, open_p50, open_mean, secured.wall_s, open.wall_s);
  }
}

// Outsiders on the secured domain: a participant with no certificate (Fast DDS's open
// defaults) and one whose identity, governance and permissions come from another CA both
// publish aircraft states and subscribe to advisories and status while a secured source
// flies LEGIT1. The service never hears them (its status counts one source and one
// aircraft, nothing rejected), none of their aircraft is advised, and they receive no
// advisory and no status; the secured display reads LEGIT1's advisories.
TEST(DdsSecurity, ParticipantsWithoutACertificateOrFromAnotherCaAreNeverHeardAndReadNothing) {
  REQUIRE_MATERIAL();
  const int domain = 192;
  Participant display(domain, "sec-display", dds::security_files(material().good, "display"));
  display.read();
  Participant open(domain, "open-intruder", {});
  open.read();
  Participant rogue(domain, "rogue-intruder", dds::security_files(material().rogue, "source"));
  rogue.read();
  auto advisord = start_advisord(domain, "sec_outsiders_advisord", {}, service_config("sec_outsiders", material().good));
  Participant source(domain, "sec-source", dds::security_files(material().good, "source"));
  source.fly({flying("LEGIT1", -20000.0f, 0.0f)});
  open.fly({flying("OPEN1", 0.0f, 15000.0f)});
  rogue.fly({flying("ROGUE1", 0.0f, -15000.0f)});

  // Ten status messages: about 5 s of service at a 0.5 s interval.
  ASSERT_TRUE(display.status.wait_for_count(10, 40s)) << advisord->output();
  advisord->signal(SIGTERM);
  ASSERT_TRUE(advisord->wait_for_exit(10s)) << advisord->output();

  EXPECT_EQ(display.advised_ids(), std::set<std::string>{"LEGIT1"}) << advisord->output();
  const dds::StatusMessage last = display.status.items().back();
  EXPECT_EQ(last.active_aircraft, 1);
  EXPECT_EQ(last.sources, 1);
  EXPECT_EQ(last.rejected.not_finite + last.rejected.out_of_range + last.rejected.time_backwards +
                last.rejected.callsign_changed + last.rejected.malformed,
            0u);
  for (Participant* outsider : {&open, &rogue}) {
    EXPECT_TRUE(outsider->advisories.items().empty());
    EXPECT_TRUE(outsider->status.items().empty());
    EXPECT_EQ(outsider->state_readers(), 0);
    EXPECT_EQ(outsider->advisory_writers(), 0);
  }
}

// A valid identity of our CA without the permission: the display's may read advisories but
// not publish states, the service's may publish advisories but not read them; Fast DDS
// refuses the endpoint when it is created. A display that presents the source's (signed)
// permissions with its own certificate is refused at start (their subjects differ).
TEST(DdsSecurity, AValidIdentityWithoutThePermissionCannotPublishStatesOrReadAdvisories) {
  REQUIRE_MATERIAL();
  const int domain = 193;
  {
    Participant display(domain, "sec-display", dds::security_files(material().good, "display"));
    EXPECT_NO_THROW(display.read());
    EXPECT_THROW(display.fly({flying("FAKE1", 0.0f, 0.0f)}), std::runtime_error);
  }
  {
    Participant service(domain, "sec-service", dds::security_files(material().good, "service"));
    EXPECT_THROW(service.read(), std::runtime_error);
    EXPECT_THROW(service.fly({flying("FAKE2", 0.0f, 0.0f)}), std::runtime_error);
  }
  dds::SecurityFiles borrowed = dds::security_files(material().good, "display");
  borrowed.permissions = dds::security_files(material().good, "source").permissions;
  EXPECT_THROW(Participant(domain, "borrowed", borrowed), std::runtime_error);
}

// The setting: dds.security in the service YAML, and a missing certificate named.
TEST(DdsSecurity, TheSettingNamesFileKeyAndMissingCertificate) {
  REQUIRE_MATERIAL();
  // Off by default: the Quick start's file and the test file leave it out.
  EXPECT_FALSE(service::load_service_config(source_path("config/service/advisord.yaml")).dds.security.enabled);
  const service::ServiceConfig on = service::load_service_config(service_config("sec_on", material().good));
  EXPECT_TRUE(on.dds.security.enabled);
  EXPECT_EQ(on.dds.security.dir, material().good);

  auto error_of = [](const std::string& security_yaml) -> std::string {
    const std::string path = ::testing::TempDir() + "sec_bad.yaml";
    std::ofstream(path) << "airport: " << source_path("config/airports/report_tma.yaml") << "\nsolver: " << kSolver
                        << "\ndds:\n  qos_file: " << qos_file() << "\n  security: " << security_yaml << "\n";
    try {
      service::load_service_config(path);
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string no_dir = error_of("{enabled: true}");
  EXPECT_NE(no_dir.find("sec_bad.yaml"), std::string::npos) << no_dir;
  EXPECT_NE(no_dir.find("dds.security.dir"), std::string::npos) << no_dir;
  const std::string not_bool = error_of("{enabled: maybe, dir: /tmp}");
  EXPECT_NE(not_bool.find("dds.security.enabled"), std::string::npos) << not_bool;
  EXPECT_NE(not_bool.find("true or false"), std::string::npos) << not_bool;
  const std::string absent = error_of("{enabled: true, dir: /nonexistent/tma-sec}");
  EXPECT_NE(absent.find("/nonexistent/tma-sec"), std::string::npos) << absent;
  EXPECT_NE(absent.find("scripts/dds-security.sh"), std::string::npos) << absent;
  const std::string unknown = error_of("{enabled: true, dir: /tmp, ca: x}");
  EXPECT_NE(unknown.find("ca"), std::string::npos) << unknown;

  // A folder without the role's certificate: the participant is not created, and the error
  // names the file.
  const fs::path partial = fs::path(::testing::TempDir()) / ("tma_security_partial_" + std::to_string(::getpid()));
  fs::remove_all(partial);
  fs::copy(material().good, partial, fs::copy_options::recursive);
  fs::remove(partial / "display" / "cert.pem");
  try {
    Participant p(194, "partial", dds::security_files(partial.string(), "display"));
    ADD_FAILURE() << "a participant was created without its certificate";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((partial / "display" / "cert.pem").string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(dds::security_files(partial.string(), "admin"), std::invalid_argument);
}

}  // namespace
}  // namespace tma::testing
