// A third party's client on another DDS vendor (Eclipse Cyclone DDS, types from its own idlc
// on idl/*.idl) against tma-advisord and tma-plant (Fast DDS) on loopback, own domain 170:
// it hears the service's advisories, states and status, its own aircraft are advised, every
// aircraft that lands or leaves is disposed on its side within one update interval, and a
// writer left at Cyclone's default QoS is heard through the service's lenient states reader
// and reported (log and status) instead of being silently ignored.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <ostream>
#include <optional>
#include <set>

#include "child_process.hpp"
#include "cyclone_client.hpp"

namespace tma::interop {
namespace {

using namespace std::chrono_literals;
using testing::ChildProcess;

// config/service/test/advisord.yaml: a 10 s update interval at clock rate 20.
constexpr double kInterval_s = 10.0;
constexpr double kRate = 20.0;
constexpr double kWallInterval_s = kInterval_s / kRate;
const std::chrono::duration<double> kWallInterval{kWallInterval_s};
constexpr double kPi = 3.14159265358979323846;

std::string source_path(const std::string& rel) { return std::string(TMA_SOURCE_DIR) + "/" + rel; }
std::string log_path(const std::string& name) { return ::testing::TempDir() + name + ".log"; }

/// An aircraft of the client's own, holding: a level circle flown counter-clockwise at
/// constant speed in the report's TMA (30 km round the runway at the origin), in the IDL's
/// units: metres of the local frame (east, north, up of the ARP), m/s, the compass heading
/// in degrees and chi_rad (CCW from east) both given.
struct OwnAircraft {
  const char* id;
  tma_idl_Role role;
  double centre_x_m, centre_y_m, radius_m, z_m, tas_mps, mass_kg;
  double exit_bearing_deg;  // departures only; NaN for arrivals (does not apply)
};

tma_idl_AircraftState state_at(const OwnAircraft& a, double time_s, double flown_s) {
  const double angle_rad = a.tas_mps * flown_s / a.radius_m;
  const double chi_rad = std::remainder(angle_rad + kPi / 2.0, 2.0 * kPi);
  tma_idl_AircraftState s{};
  std::strncpy(s.id, a.id, sizeof s.id - 1);
  std::strncpy(s.callsign, a.id, sizeof s.callsign - 1);
  std::strncpy(s.icao_type, "A320", sizeof s.icao_type - 1);
  s.role = a.role;
  s.time_s = time_s;
  s.position = {NAN, NAN, NAN};  // no geodetic position: the local state is given
  s.local_state = {a.centre_x_m + a.radius_m * std::cos(angle_rad), a.centre_y_m + a.radius_m * std::sin(angle_rad),
                   a.z_m, chi_rad};
  s.tas_mps = a.tas_mps;
  s.heading_deg = std::fmod(450.0 - chi_rad * 180.0 / kPi, 360.0);
  s.vertical_rate_mps = 0.0;
  s.mass_kg = a.mass_kg;
  const bool departure = a.role == tma_idl_ROLE_DEPARTURE;
  s.intent = {a.exit_bearing_deg, departure ? 5000.0 : NAN, departure ? 128.6 : NAN};
  s.source = tma_idl_SOURCE_LIVE;
  return s;
}

// Clear of each other and of the plant's traffic (short_mixed.yaml: arrivals from the east
// along y = 0..3 km below 1 km, departures climbing out to the west). CYC2 and CYCLONE03
// leave during the run: a short id, whose key payload Fast DDS 2.9 takes for the instance
// handle (src/adapters/dds/key_payload.hpp), and one of 9 characters, whose payload it
// does not; their different lengths also exercise clean_key_type.hpp.
const OwnAircraft kOwn[] = {
    {"CYC1", tma_idl_ROLE_DEPARTURE, 8000, 16000, 3000, 2500, 120, 65000, 0},
    {"CYC2", tma_idl_ROLE_DEPARTURE, 8000, -16000, 3000, 3000, 120, 65000, 180},
    {"CYCLONE03", tma_idl_ROLE_ARRIVAL, 21000, -6000, 3000, 1800, 100, 60000, NAN},
};
const std::set<std::string> kLeaving{"CYC2", "CYCLONE03"};
const OwnAircraft kDefaultQos{"CYCDEF", tma_idl_ROLE_DEPARTURE, -5000, 20000, 3000, 4000, 120, 65000, 330};
const std::set<std::string> kPlantIds{"ARR1", "ARR2", "DEP1", "DEP2"};

std::size_t advisories_for(const CycloneClient& c, const std::string& id) {
  std::size_t n = 0;
  for (const ReceivedAdvisory& a : c.advisories) n += a.id == id ? 1 : 0;
  return n;
}

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

/// One deployment of the test: the network profile every participant uses and its domain.
struct Network {
  const char* name;  ///< dds.network in the service's YAML, tma-plant's --network
  int domain;
  /// The Cyclone side's CYCLONEDDS_URI; null: Cyclone's defaults (the variable unset).
  const char* cyclone_uri;
};

// Cyclone restricted to 127.0.0.1: its only interface, no multicast (so discovery is unicast
// to its peers), 127.0.0.1 as the peer, a participant index so that its unicast discovery
// port is one a peer's initial-peer list probes (docs/dds-interface.md).
constexpr const char* kCycloneLoopbackUri =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";

// gtest names the variants by it (ctest shows it instead of the struct's bytes).
void PrintTo(const Network& n, std::ostream* os) { *os << n.name; }

const Network kNetworks[] = {{"loopback", 180, kCycloneLoopbackUri}, {"host", 181, nullptr}};

/// The test service config (config/service/test/advisord.yaml) with dds.network set to
/// `network`, written to the test's temporary folder: its relative paths (airport, solver,
/// qos_file) made absolute, as the copy no longer sits beside them. Empty (and a test
/// failure) if the file no longer has the lines this rewrites.
std::string service_config_for(const std::string& network) {
  std::ifstream in(source_path("config/service/test/advisord.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string dir = source_path("config/service/test/");
  const std::pair<std::string, std::string> edits[] = {
      {"airport: ../../airports/", "airport: " + dir + "../../airports/"},
      {"solver: solver.yaml", "solver: " + dir + "solver.yaml"},
      {"qos_file: ../qos.xml", "qos_file: " + dir + "../qos.xml"},
      {"network: loopback", "network: " + network},
  };
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    if (at == std::string::npos) {
      ADD_FAILURE() << "config/service/test/advisord.yaml has no '" << from << "'";
      return "";
    }
    text.replace(at, from.size(), to);
  }
  const std::string path = ::testing::TempDir() + "interop_cyclone_advisord_" + network + ".yaml";
  std::ofstream(path) << text;
  return path;
}

class InteropCyclone : public ::testing::TestWithParam<Network> {};

TEST_P(InteropCyclone, CycloneClientIsAdvisedSeesEveryDisposalAndADefaultQosWriterIsHeard) {
  const Network& net = GetParam();
  const std::string config = service_config_for(net.name);
  ASSERT_FALSE(config.empty());
  // Read by Cyclone when the client's participant creates the domain (each test process
  // creates it once; ctest runs each variant in a process of its own).
  if (net.cyclone_uri != nullptr) {
    ASSERT_EQ(setenv("CYCLONEDDS_URI", net.cyclone_uri, 1), 0);
  } else {
    ASSERT_EQ(unsetenv("CYCLONEDDS_URI"), 0);
  }
  const std::string tag = std::string("interop_cyclone_") + net.name;
  CycloneClient client(net.domain, kWallInterval_s);
  ChildProcess advisord({TMA_ADVISORD_EXE, config, "--domain", std::to_string(net.domain), "--threads", "2"},
                        log_path(tag + "_advisord"));
  ChildProcess plant({TMA_PLANT_EXE, source_path("config/service/test/short_mixed.yaml"), "--domain",
                      std::to_string(net.domain), "--qos", source_path("config/service/qos.xml"), "--network",
                      net.name, "--rate", std::to_string(kRate), "--quiet"},
                     log_path(tag + "_plant"));

  // The client's aircraft are timed on the plant's clock (the service judges every source
  // against the source time it has learnt): the plant's newest sample time, run on at K.
  const auto source_now = [&client]() -> std::optional<double> {
    std::optional<double> t;
    Clock::time_point at;
    for (const std::string& id : kPlantIds) {
      const auto it = client.states.find(id);
      if (it != client.states.end() && (!t || it->second.time_s > *t)) {
        t = it->second.time_s;
        at = it->second.at;
      }
    }
    if (!t) return std::nullopt;
    return *t + kRate * seconds_between(at, Clock::now());
  };

  std::set<std::string> flying;
  for (const OwnAircraft& a : kOwn) flying.insert(a.id);
  std::map<std::string, Clock::time_point> left;  ///< own aircraft disposed of, when
  std::optional<double> first_own_s;
  Clock::time_point next_write = Clock::now();
  std::optional<int> plant_rc;
  const auto until = Clock::now() + 90s;
  while (!plant_rc && Clock::now() < until) {
    client.poll(20ms);
    plant_rc = plant.wait_for_exit(0ms);
    const std::optional<double> now_s = source_now();
    if (!now_s || Clock::now() < next_write) continue;
    // One sample per aircraft per update interval, as the offered Deadline promises.
    next_write += std::chrono::duration_cast<Clock::duration>(kWallInterval);
    if (!first_own_s) first_own_s = *now_s;
    const double flown_s = *now_s - *first_own_s;
    for (const OwnAircraft& a : kOwn) {
      if (flying.count(a.id) == 0) continue;
      EXPECT_TRUE(client.write_state(state_at(a, *now_s, flown_s))) << a.id;
    }
    client.write_state_default_qos(state_at(kDefaultQos, *now_s, flown_s));
    // They leave once advised a few times: their advisories must go with them.
    for (const std::string& id : kLeaving) {
      if (left.count(id) != 0 || advisories_for(client, id) < 3) continue;
      ASSERT_TRUE(client.dispose_state(id)) << id;
      flying.erase(id);
      left[id] = Clock::now();
    }
  }
  ASSERT_TRUE(plant_rc) << "tma-plant did not finish\n" << plant.output();
  // Every plant aircraft landed or left (so each must be disposed of below). Its exit code
  // also counts separation losses, the solver's business, tested in ClosedLoopDds.
  EXPECT_NE(plant.output().find("total: 2 landed, 2 exited, 0 failed"), std::string::npos) << plant.output();
  // The plant's last disposals, and the service's answer to them, within two intervals.
  for (const auto end = Clock::now() + 2 * kWallInterval; Clock::now() < end;) client.poll(20ms);
  advisord.signal(SIGTERM);
  ASSERT_TRUE(advisord.wait_for_exit(10s)) << advisord.output();
  const std::string service_log = advisord.output();

  // Every advisory decodes with finite values (XCDR1, the bounded strings and the
  // trajectory sequence as Fast DDS wrote them).
  ASSERT_FALSE(client.advisories.empty()) << service_log;
  for (const ReceivedAdvisory& a : client.advisories) {
    EXPECT_EQ(a.non_finite, "") << a.id << " update " << a.update;
  }
  // The plant's aircraft: heard, advised, and, once landed or gone, disposed of (the
  // service's and the plant's writers dispose, then unregister: NOT_ALIVE_DISPOSED) within
  // one update interval of their last state, and their advisories within one more.
  // Jitter allowance: a quarter interval (two 2-core processes and this one).
  const double kAllow_s = 1.25 * kWallInterval_s;
  double slowest_s = 0;  // the slowest disposal, for the log
  for (const std::string& id : kPlantIds) {
    ASSERT_EQ(client.states.count(id), 1u) << id << " never heard";
    EXPECT_GT(advisories_for(client, id), 0u) << id;
    const auto state_gone = client.states_gone.find(id);
    ASSERT_NE(state_gone, client.states_gone.end()) << id << "'s state never disposed on the Cyclone side";
    EXPECT_EQ(state_gone->second.state, DDS_IST_NOT_ALIVE_DISPOSED) << id;
    const double state_s = seconds_between(client.states.at(id).at, state_gone->second.at);
    EXPECT_LE(state_s, kAllow_s) << id;
    const auto advisory_gone = client.advisories_gone.find(id);
    ASSERT_NE(advisory_gone, client.advisories_gone.end()) << id << "'s advisory never disposed on the Cyclone side";
    EXPECT_EQ(advisory_gone->second.state, DDS_IST_NOT_ALIVE_DISPOSED) << id;
    const double advisory_s = seconds_between(state_gone->second.at, advisory_gone->second.at);
    EXPECT_LE(advisory_s, kAllow_s) << id;
    slowest_s = std::max({slowest_s, state_s, advisory_s});
  }
  // The client's own aircraft are advised; the one that left is no longer.
  for (const OwnAircraft& a : kOwn) {
    EXPECT_GE(advisories_for(client, a.id), 3u) << a.id << "\n" << service_log;
  }
  for (const std::string& id : kLeaving) {
    ASSERT_EQ(left.count(id), 1u) << id << " was never advised enough to leave";
    const auto gone = client.advisories_gone.find(id);
    ASSERT_NE(gone, client.advisories_gone.end()) << id << "'s advisory never disposed\n" << service_log;
    EXPECT_EQ(gone->second.state, DDS_IST_NOT_ALIVE_DISPOSED) << id;
    const double advisory_s = seconds_between(left.at(id), gone->second.at);
    EXPECT_LE(advisory_s, kAllow_s) << id;
    slowest_s = std::max(slowest_s, advisory_s);
  }
  std::printf("slowest disposal %.3f s (one interval %.3f s); %zu advisories\n", slowest_s, kWallInterval_s,
              client.advisories.size());

  // The default-QoS writer (VOLATILE, no lease, no Deadline) is heard through the service's
  // lenient states reader, with a warning in its log, and counted in the status: its
  // aircraft is advised like the others.
  ASSERT_FALSE(client.statuses.empty());
  std::uint32_t incompatible = 0, lenient = 0;
  for (const tma_idl_ServiceStatus& s : client.statuses) {
    incompatible = std::max(incompatible, s.incompatible_state_writers);
    lenient = std::max(lenient, s.lenient_state_writers);
    // What a client needs to set its own Deadline (interval / K) is published.
    EXPECT_DOUBLE_EQ(s.update_interval_s, kInterval_s);
    EXPECT_DOUBLE_EQ(s.clock_rate, kRate);
  }
  EXPECT_GE(advisories_for(client, kDefaultQos.id), 3u) << "the default-QoS writer's aircraft was not advised\n"
                                                        << service_log;
  EXPECT_EQ(lenient, 1u) << "one default-QoS writer; the client's strict writer is not lenient";
  EXPECT_EQ(incompatible, 1u);
  EXPECT_NE(service_log.find("heard with lenient QoS: offered VOLATILE, asks TRANSIENT_LOCAL for late-joiner state"),
            std::string::npos)
      << service_log;
  // The service ran the profile asked for (its log names it on start).
  EXPECT_NE(service_log.find(std::string("network ") + net.name), std::string::npos) << service_log;
}

INSTANTIATE_TEST_SUITE_P(Networks, InteropCyclone, ::testing::ValuesIn(kNetworks),
                         [](const ::testing::TestParamInfo<Network>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace tma::interop
