#pragma once
/// @file harness.hpp
/// @brief Integration-test helpers: the tools as real processes on a test's own DDS domain,
/// and an in-process "display" that subscribes to advisories and status (and can act as a
/// state source), all through src/adapters/dds on loopback.
#include <atomic>
#include <cmath>
#include <functional>
#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "adapters/dds/endpoints.hpp"
#include "child_process.hpp"
#include "inbox.hpp"

namespace tma::testing {

inline std::string source_path(const std::string& rel) { return std::string(TMA_SOURCE_DIR) + "/" + rel; }
inline std::string qos_file() { return source_path("config/service/qos.xml"); }
inline std::string log_path(const std::string& name) { return ::testing::TempDir() + name + ".log"; }
/// The network profile of the test service config (config/service/test/advisord.yaml's
/// dds.network): every participant of a test uses it, tma-plant through --network and the
/// test's own through kTestParticipantProfile (a loopback participant and a host one do
/// not discover each other).
inline constexpr const char* kTestNetwork = "loopback";
inline constexpr const char* kTestParticipantProfile = "tma_participant_loopback";

/// tma-advisord on the test config (config/service/test/advisord.yaml) and `domain`.
inline std::unique_ptr<ChildProcess> start_advisord(int domain, const std::string& log,
                                                     std::vector<std::string> extra = {},
                                                     const std::string& config = source_path("config/service/test/advisord.yaml")) {
  std::vector<std::string> args{TMA_ADVISORD_EXE, config, "--domain", std::to_string(domain), "--threads", "2"};
  args.insert(args.end(), extra.begin(), extra.end());
  return std::make_unique<ChildProcess>(args, log_path(log));
}

/// tma-plant on `scenario` and `domain`.
inline std::unique_ptr<ChildProcess> start_plant(int domain, const std::string& scenario, const std::string& log,
                                                 std::vector<std::string> extra = {}) {
  std::vector<std::string> args{TMA_PLANT_EXE, scenario, "--domain", std::to_string(domain), "--qos", qos_file(),
                                "--network", kTestNetwork};
  args.insert(args.end(), extra.begin(), extra.end());
  return std::make_unique<ChildProcess>(args, log_path(log));
}

/// What a controller display sees, with arrival times; optionally a state source too.
class Display {
 public:
  using Clock = std::chrono::steady_clock;
  struct Received {
    dds::AdvisoryMessage advisory;
    Clock::time_point at;
  };
  struct Alive {
    int writers;
    Clock::time_point at;
  };

  /// `state_deadline_s`: what the source side offers; the service's state reader asks for
  /// 1.5 update intervals, so a source must promise at least that rate.
  /// `advisories_profile`: a display's reader keeps the latest advisory per aircraft, so a
  /// test process starved of CPU may see an update's advisory replaced by the next before it
  /// takes it; tests that check every update read as a recorder (config/service/qos.xml).
  explicit Display(int domain, double state_deadline_s = 0.5,
                   const std::string& advisories_profile = "tma_advisories_reader") {
    dds::DomainSettings s;
    s.domain_id = domain;
    s.qos_file = qos_file();
    s.participant_profile = kTestParticipantProfile;
    s.participant_name = "test-display";
    domain_ = std::make_unique<dds::Domain>(s);
    states_ = std::make_unique<dds::Writer<dds::StateMessage>>(*domain_, "tma/aircraft_states",
                                                               dds::EndpointQos{"tma_states_writer", state_deadline_s});
    dds::ReaderHandlers<dds::AdvisoryMessage> ah;
    ah.on_sample = [this](dds::AdvisoryMessage&& a) { advisories.push(Received{std::move(a), Clock::now()}); };
    ah.on_liveliness = [this](int n) { service_alive.push(Alive{n, Clock::now()}); };
    advisory_reader_ = std::make_unique<dds::Reader<dds::AdvisoryMessage>>(
        *domain_, "tma/advisories", dds::EndpointQos{advisories_profile, std::nullopt}, ah);
    dds::ReaderHandlers<dds::StatusMessage> sh;
    sh.on_sample = [this](dds::StatusMessage&& m) { status.push(std::move(m)); };
    status_reader_ = std::make_unique<dds::Reader<dds::StatusMessage>>(
        *domain_, "tma/service_status", dds::EndpointQos{"tma_status_reader", std::nullopt}, sh);
  }
  ~Display() {
    status_reader_.reset();
    advisory_reader_.reset();
    states_.reset();
    domain_.reset();
  }

  dds::Writer<dds::StateMessage>& states() { return *states_; }

  /// Advisories received per update number, as ids.
  std::map<std::uint32_t, std::vector<std::string>> advised_per_update() const {
    std::map<std::uint32_t, std::vector<std::string>> m;
    for (const Received& r : advisories.items()) m[r.advisory.update].push_back(r.advisory.id);
    return m;
  }

  Inbox<Received> advisories;
  Inbox<dds::StatusMessage> status;
  Inbox<Alive> service_alive;

 private:
  std::unique_ptr<dds::Domain> domain_;
  std::unique_ptr<dds::Writer<dds::StateMessage>> states_;
  std::unique_ptr<dds::Reader<dds::AdvisoryMessage>> advisory_reader_;
  std::unique_ptr<dds::Reader<dds::StatusMessage>> status_reader_;
};

/// A simple state source: aircraft flying straight and level, one sample each per
/// `period`, from its own thread, until destroyed. `tweak` may corrupt a sample (by index).
/// Sample `m` (its state at cycle 0) at cycle k of a source that writes every 10 s of
/// simulated time: flown straight on at its airspeed and heading.
inline dds::StateMessage straight_at_cycle(dds::StateMessage m, int k) {
  const double dt = 10.0 * k;
  m.time_s += dt;
  m.state.x_m += static_cast<real>(std::cos(m.state.chi_rad) * m.state.tas_mps * dt);
  m.state.y_m += static_cast<real>(std::sin(m.state.chi_rad) * m.state.tas_mps * dt);
  return m;
}

class StraightSource {
 public:
  using Tweak = std::function<void(int cycle, dds::StateMessage& m)>;
  StraightSource(Display& display, std::vector<dds::StateMessage> aircraft, std::chrono::milliseconds period,
                 Tweak tweak = {})
      : thread_([this, &display, aircraft, period, tweak] {
          const auto start = std::chrono::steady_clock::now();
          for (int k = 0; !stop_; ++k) {
            for (const dds::StateMessage& first : aircraft) {
              dds::StateMessage m = straight_at_cycle(first, k);
              if (tweak) tweak(k, m);
              display.states().write(m);
            }
            cycles_ = k + 1;
            std::this_thread::sleep_until(start + period * (k + 1));
          }
        }) {}
  ~StraightSource() {
    stop_ = true;
    thread_.join();
  }
  int cycles() const { return cycles_; }

 private:
  std::atomic<bool> stop_{false};
  std::atomic<int> cycles_{0};
  std::thread thread_;
};

/// A departure-like aircraft in level flight, well clear of the others when `x_m` differs.
inline dds::StateMessage flying(const std::string& id, real x_m, real y_m, const std::string& type = "A320") {
  dds::StateMessage m;
  m.id = id;
  m.callsign = id;
  m.icao_type = type;
  m.role = Role::Departure;
  m.role_code = 1;
  m.time_s = 0.0;
  m.state = AircraftState{x_m, y_m, 3000.0f, 120.0f, 0.0f, 65000.0f};
  m.intent.desired_bearing_rad = 0.0f;
  m.intent.target_alt_m = 5000.0f;
  m.intent.target_tas_mps = 128.6f;
  return m;
}

}  // namespace tma::testing
