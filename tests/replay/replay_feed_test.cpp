// tma-replay over Fast DDS on loopback (domains 141-143): one hour of the SFO day at 500x into
// a test subscriber reproduces the cleaned, resampled states exactly (count, ids, values) and
// disposes every flight; bad options name the option; SIGINT stops it cleanly.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <map>
#include <set>
#include <utility>

#include "adapters/dds/domain.hpp"
#include "adapters/dds/endpoints.hpp"
#include "adapters/geodesy/local_frame.hpp"
#include "adapters/traffic/core_conversion.hpp"
#include "adapters/traffic/ourairports.hpp"
#include "adapters/traffic/resample.hpp"
#include "adapters/traffic/sfo_swim_reader.hpp"
#include "adapters/traffic/tma_clip.hpp"
#include "adapters/traffic/track_cleaner.hpp"
#include "core/entry_states.hpp"
#include "core/performance.hpp"
#include "inbox.hpp"
#include "replay_process.hpp"

namespace tma::testing {
namespace {

using namespace std::chrono_literals;

/// A state subscriber with the service's reader profile and no Deadline of its own.
class StateRecorder {
 public:
  explicit StateRecorder(int domain) {
    domain_ = test_domain(domain, "test-recorder");
    dds::ReaderHandlers<dds::StateMessage> h;
    h.on_sample = [this](dds::StateMessage&& m) { samples.push(std::move(m)); };
    h.on_disposed = [this](const std::string& id) { disposed.push(id); };
    reader_ = std::make_unique<dds::Reader<dds::StateMessage>>(*domain_, "tma/aircraft_states",
                                                               dds::EndpointQos{"tma_states_reader", std::nullopt}, h);
  }
  ~StateRecorder() {
    reader_.reset();
    domain_.reset();
  }
  Inbox<dds::StateMessage> samples;
  Inbox<std::string> disposed;

 private:
  std::unique_ptr<dds::Domain> domain_;
  std::unique_ptr<dds::Reader<dds::StateMessage>> reader_;
};

/// What the replay should publish, computed here from the raw files with the traffic
/// adapters directly: read, clean, clip to 50 km, resample to 10 s, keep [from, to).
struct Expected {
  std::map<std::pair<std::string, double>, dds::StateMessage> samples;  ///< by (id, time)
  std::map<std::string, double> last_time_s;
};

Expected expected_states(double from_s, double to_s) {
  traffic::AirportOptions ao;
  ao.arrival_runway = "28L";
  ao.departure_runway = "1R";
  ao.tma_radius_m = 50000;
  const Airport airport = traffic::load_ourairports_airport(shared_data("airports/ourairports-runways.csv"), "KSFO", ao);
  const geodesy::LocalFrame frame = geodesy::make_local_frame(airport);
  traffic::ReadResult read = traffic::read_sfo_swim(shared_data("sfo-swim-2020-03-02"));
  traffic::RejectionLog log;
  traffic::clean_tracks(read.tracks, frame, traffic::CleaningSettings{}, log);
  // The built-in A320 gives every type's mass (no OpenAP folder): SPEC masses.
  const PerformanceParams a320 = a320_performance();
  Expected e;
  for (const traffic::Track& t : read.tracks) {
    const auto p = traffic::clip_to_tma(t, 50000);
    if (!p || p->exit_time_s < from_s || p->entry_time_s >= to_s) continue;
    const traffic::Track ticks = traffic::resample(p->track, traffic::ResampleSettings{10.0, 300.0});
    for (const traffic::TrackPoint& pt : ticks.points) {
      if (pt.time_s < from_s || pt.time_s >= to_s) continue;
      dds::StateMessage m;
      m.id = t.flight_id;
      m.callsign = t.callsign;
      m.icao_type = t.icao_type;
      m.role = t.role == traffic::TrackRole::Departure ? Role::Departure : Role::Arrival;
      m.time_s = pt.time_s;
      m.lat_deg = pt.lat_deg;
      m.lon_deg = pt.lon_deg;
      m.state = traffic::to_aircraft_state(pt, m.role == Role::Departure ? a320.mtow_kg : arrival_mass_kg(a320));
      e.samples[{m.id, m.time_s}] = m;
      e.last_time_s[m.id] = std::max(e.last_time_s[m.id], m.time_s);
    }
  }
  return e;
}

TEST(ReplayFeed, AnHourOfTheSfoDayReproducesTheCleanedStates) {
  const int domain = 141;
  const double from_s = kBusyHourStartS, to_s = kBusyHourStartS + 3600;
  const Expected expected = expected_states(from_s, to_s);
  ASSERT_GT(expected.samples.size(), 2000u);
  StateRecorder recorder(domain);
  auto replay = start_replay(domain, from_s, to_s, 500.0, "replay_hour");
  const std::optional<int> rc = replay->wait_for_exit(60s);
  ASSERT_TRUE(rc) << "tma-replay did not finish\n" << replay->output();
  EXPECT_EQ(*rc, 0) << replay->output();
  // Every disposal comes after the flight's samples; wait for the last ones to be taken.
  recorder.disposed.wait_for_count(expected.last_time_s.size(), 5s);

  const std::vector<dds::StateMessage> got = recorder.samples.items();
  EXPECT_EQ(got.size(), expected.samples.size());
  std::set<std::pair<std::string, double>> seen;
  std::size_t mismatched = 0;
  for (const dds::StateMessage& m : got) {
    EXPECT_TRUE(seen.insert({m.id, m.time_s}).second) << "duplicate " << m.id << " at " << m.time_s;
    const auto it = expected.samples.find({m.id, m.time_s});
    if (it == expected.samples.end()) {
      ADD_FAILURE() << "unexpected sample of " << m.id << " at " << m.time_s;
      continue;
    }
    const dds::StateMessage& x = it->second;
    // The model state travels bit for bit (floats as doubles, state_conversion.hpp).
    const bool same = m.state.x_m == x.state.x_m && m.state.y_m == x.state.y_m && m.state.z_m == x.state.z_m &&
                      m.state.tas_mps == x.state.tas_mps && m.state.chi_rad == x.state.chi_rad &&
                      m.state.mass_kg == x.state.mass_kg && m.lat_deg == x.lat_deg && m.lon_deg == x.lon_deg &&
                      m.callsign == x.callsign && m.icao_type == x.icao_type && m.role == x.role &&
                      m.source == dds::StateSource::Replay;
    if (!same && ++mismatched <= 5) ADD_FAILURE() << "values of " << m.id << " at " << m.time_s << " differ";
    // An arrival's intent does not apply: NaN on the wire (docs/dds-interface.md).
    if (m.role == Role::Arrival) {
      EXPECT_TRUE(std::isnan(m.intent.desired_bearing_rad) && std::isnan(m.intent.target_alt_m) &&
                  std::isnan(m.intent.target_tas_mps))
          << m.id;
    }
  }
  EXPECT_EQ(mismatched, 0u);
  std::set<std::string> ids;
  for (const auto& [key, m] : expected.samples) ids.insert(key.first);
  const std::vector<std::string> disposed = recorder.disposed.items();
  EXPECT_EQ(std::set<std::string>(disposed.begin(), disposed.end()), ids);
  EXPECT_EQ(disposed.size(), ids.size());
  const std::vector<int> counts = published_counts(replay->output());
  ASSERT_EQ(counts.size(), 6u) << replay->output();
  EXPECT_EQ(counts[0], static_cast<int>(expected.samples.size()));
  EXPECT_EQ(counts[4], static_cast<int>(ids.size()));
  std::cout << "replayed " << got.size() << " samples of " << ids.size() << " flights, " << disposed.size()
            << " disposed\n" << replay->output();
}

std::pair<int, std::string> run_with(std::vector<std::string> bad) {
  auto replay = start_replay(142, kBusyHourStartS, kBusyHourStartS + 600, 100.0, "replay_bad_option", bad);
  const std::optional<int> rc = replay->wait_for_exit(30s);
  return {rc ? *rc : -1, replay->output()};
}

TEST(ReplayFeed, BadOptionsNameTheOptionAndWhatItAllows) {
  auto [rc, out] = run_with({"--rate", "0"});
  EXPECT_NE(rc, 0);
  EXPECT_NE(out.find("--rate"), std::string::npos) << out;
  EXPECT_NE(out.find("0.01"), std::string::npos) << out;
  std::tie(rc, out) = run_with({"--from", "yesterday"});
  EXPECT_EQ(rc, 2);
  EXPECT_NE(out.find("--from 'yesterday' is not a time"), std::string::npos) << out;
  std::tie(rc, out) = run_with({"--arrival-runway", "99X"});
  EXPECT_EQ(rc, 2);
  EXPECT_NE(out.find("no runway end '99X'"), std::string::npos) << out;
  std::tie(rc, out) = run_with({"--data", "/nonexistent/sfo"});
  EXPECT_EQ(rc, 2);
  EXPECT_NE(out.find("/nonexistent/sfo"), std::string::npos) << out;
}

TEST(ReplayFeed, SigintStopsCleanlyAndDisposesEveryFlight) {
  // Real time, nobody listening: it would take an hour.
  auto replay = start_replay(143, kBusyHourStartS, kBusyHourStartS + 3600, 1.0, "replay_sigint",
                             {"--wait-subscriber", "0"});
  std::this_thread::sleep_for(1500ms);
  replay->signal(SIGINT);
  const std::optional<int> rc = replay->wait_for_exit(10s);
  ASSERT_TRUE(rc) << "tma-replay did not stop on SIGINT\n" << replay->output();
  EXPECT_EQ(*rc, 4) << replay->output();
  const std::string out = replay->output();
  EXPECT_NE(out.find("(stopped early)"), std::string::npos) << out;
  const std::vector<int> counts = published_counts(out);
  ASSERT_EQ(counts.size(), 6u) << out;
  EXPECT_GT(counts[0], 0) << out;
  EXPECT_LT(counts[0], counts[1]) << out;
  EXPECT_EQ(counts[5], counts[4]) << "every flight started is disposed\n" << out;
}

}  // namespace
}  // namespace tma::testing
