// Frames without a server: conflict pairs, dead reckoning, a played-back run's frames
// against its trajectory, and the JSON's units at the edge.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "adapters/display/conflict_pairs.hpp"
#include "adapters/display/display_json.hpp"
#include "adapters/display/event_hub.hpp"
#include "adapters/display/playback.hpp"
#include "core/constants.hpp"

namespace tma::display {
namespace {

const std::string kData = std::string(TMA_SOURCE_DIR) + "/tests/display/data";

DisplayAircraft at(const std::string& id, double x_m, double y_m, double z_m, double chi_rad, double tas_mps = 120) {
  DisplayAircraft a;
  a.id = id;
  a.state.x_m = static_cast<real>(x_m);
  a.state.y_m = static_cast<real>(y_m);
  a.state.z_m = static_cast<real>(z_m);
  a.state.chi_rad = static_cast<real>(chi_rad);
  a.state.tas_mps = static_cast<real>(tas_mps);
  a.predicted = dead_reckon(a.state, 0, 0, 10, 6);
  return a;
}

TEST(Conflicts, HeadOnPairIsFoundOnceAndParallelOrStackedPairsAreNot) {
  const SeparationMinima m;  // 3 NM, 1,000 ft
  // Closing at 240 m/s from 20 km: inside 3 NM after (20000 - 5556) / 240 = 60.2 s; the
  // horizon's last point is at 60 s, 5.6 km apart: just outside. From 18 km: inside at 60 s.
  const std::vector<DisplayAircraft> far{at("W", -10000, 0, 3000, 0), at("E", 10000, 0, 3000, kPi)};
  EXPECT_TRUE(find_conflicts(far, m).empty());
  const std::vector<DisplayAircraft> near{at("W", -9000, 0, 3000, 0), at("E", 9000, 0, 3000, kPi)};
  const auto pairs = find_conflicts(near, m);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].a, "W");
  EXPECT_EQ(pairs[0].b, "E");
  EXPECT_NEAR(pairs[0].time_s, 60, 1e-6);
  EXPECT_NEAR(pairs[0].lateral_m, 18000 - 2 * 120 * 60, 1);
  // 1,000 ft apart vertically: separated, however close laterally.
  const std::vector<DisplayAircraft> stacked{at("W", -9000, 0, 3000, 0), at("E", 9000, 0, 3000 + 304.8, kPi)};
  EXPECT_TRUE(find_conflicts(stacked, m).empty());
  // Side by side, 4 km apart, same heading: never inside 3 NM.
  const std::vector<DisplayAircraft> parallel{at("A", 0, 0, 3000, 0), at("B", 0, 6000, 3000, 0)};
  EXPECT_TRUE(find_conflicts(parallel, m).empty());
}

TEST(DeadReckoning, FliesTheHeadingCcwFromEast) {
  AircraftState s;
  s.chi_rad = static_cast<real>(kPi / 2);  // north
  s.tas_mps = 100;
  const auto p = dead_reckon(s, 5, 100, 10, 3);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[2].time_s, 130, 1e-9);
  EXPECT_NEAR(p[2].x_m, 0, 1e-3);
  EXPECT_NEAR(p[2].y_m, 3000, 1e-2);
  EXPECT_NEAR(p[2].z_m, 150, 1e-9);
}

TEST(Playback, FramesHoldExactlyTheAircraftOfEachStepAndTheHeadOnConflict) {
  PlaybackSettings ps;
  ps.horizon_steps = 6;
  output::RunResults results;
  const auto frames = load_playback(kData + "/head_on", ps, &results);
  const auto rows = output::read_trajectory_csv(kData + "/head_on/trajectory.csv");
  std::map<int, std::set<std::string>> by_step;
  for (const TrajectoryRow& r : rows) by_step[r.step].insert(r.id);
  ASSERT_EQ(frames.size(), by_step.size());
  bool conflict = false;
  for (const DisplayFrame& f : frames) {
    std::set<std::string> ids;
    for (const DisplayAircraft& a : f.aircraft) ids.insert(a.id);
    EXPECT_EQ(ids, by_step[static_cast<int>(f.update)]) << "step " << f.update;
    ASSERT_TRUE(f.status);
    EXPECT_EQ(f.status->active_aircraft, static_cast<int>(ids.size()));
    EXPECT_LT(f.status->solve_ms, 0);  // a run keeps no per-update solve times
    for (const ConflictPair& c : f.conflicts) conflict = conflict || (c.a == "WEST" && c.b == "EAST") || (c.a == "EAST" && c.b == "WEST");
  }
  EXPECT_TRUE(conflict) << "the head-on pair flown straight on loses separation in the first updates";
  // Departures of A320s, as results.json has them.
  EXPECT_EQ(frames.front().aircraft.front().type, "A320");
  EXPECT_EQ(frames.front().aircraft.front().role, Role::Departure);
}

TEST(Json, ControllerUnitsAtTheEdge) {
  DisplayFrame f;
  f.update = 7;
  DisplayAircraft a = at("A", 1000, 2000, 3048, kPi / 2, 128.6);  // 10,000 ft, north, 250 kt
  a.ground_speed_mps = 128.6;
  a.vertical_rate_mps = -5.08;  // -1,000 fpm
  Advice adv;
  adv.heading_deg = 90;
  adv.altitude_ft = 9000;
  adv.flags.fallback = true;
  a.advice = adv;
  f.aircraft.push_back(a);
  const auto j = frame_json(f);
  const auto& o = j["aircraft"][0];
  EXPECT_EQ(j["type"], "frame");
  EXPECT_EQ(j["update"], 7);
  EXPECT_EQ(o["alt_ft"], 10000.0);
  EXPECT_EQ(o["hdg_deg"], 0.0);  // compass: north
  EXPECT_EQ(o["gs_kt"], 250.0);
  EXPECT_EQ(o["vs_fpm"], -1000.0);
  EXPECT_EQ(o["advice"]["hdg_deg"], 90.0);
  EXPECT_EQ(o["advice"]["flags"]["fallback"], true);
  EXPECT_TRUE(j["status"].is_null());
}

TEST(EventHub, ANewStreamGetsTheSceneAndTheLatestFramesAndASlowOneSkips) {
  EventHub hub(4, 2);
  hub.set_scene("S");
  for (int i = 1; i <= 3; ++i) hub.publish("frame", std::to_string(i));
  std::uint64_t seq = hub.start_seq(), scene = 0;
  EventBatch b = hub.wait(seq, scene, std::chrono::milliseconds(0));
  ASSERT_EQ(b.events.size(), 3u);
  EXPECT_EQ(b.events[0].name, "scene");
  EXPECT_EQ(b.events[1].data, "2");
  EXPECT_EQ(b.events[2].data, "3");
  for (int i = 4; i <= 10; ++i) hub.publish("frame", std::to_string(i));  // 7 more: the ring keeps 4
  b = hub.wait(seq, scene, std::chrono::milliseconds(0));
  EXPECT_EQ(b.skipped, 3u);
  ASSERT_EQ(b.events.size(), 4u);
  EXPECT_EQ(b.events.front().data, "7");
  b = hub.wait(seq, scene, std::chrono::milliseconds(10));  // nothing new: times out empty
  EXPECT_TRUE(b.events.empty());
  hub.close();
  EXPECT_TRUE(hub.wait(seq, scene, std::chrono::milliseconds(1000)).closed);
}

}  // namespace
}  // namespace tma::display
