// Traffic picture (no DDS): each rejection reason is counted and logged once per aircraft
// and reason, the aircraft keeps its last valid state, unknown types get a flagged
// surrogate, and the active set follows first-seen order and the staleness limit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "service/aircraft_types.hpp"
#include "service/traffic_picture.hpp"

namespace tma::service {
namespace {

using namespace std::chrono_literals;

struct Logged {
  std::string id;
  RejectReason reason;
};

dds::StateMessage sample(const std::string& id, double t, const std::string& callsign = "") {
  dds::StateMessage m;
  m.id = id;
  m.callsign = callsign.empty() ? id : callsign;
  m.icao_type = "A320";
  m.time_s = t;
  m.state = AircraftState{1000.0f, 2000.0f, 3000.0f, 120.0f, 1.0f, 60000.0f};
  return m;
}

class PictureTest : public ::testing::Test {
 protected:
  AircraftTypes types{""};
  std::vector<Logged> logged;
  std::vector<std::string> surrogates;
  TrafficPicture picture{PictureSettings{},
                         [this](const std::string& t) { return types.resolve(t); },
                         [this](const std::string& id, RejectReason r, const std::string&) { logged.push_back({id, r}); },
                         [this](const std::string& id, const std::string&, const TypeInfo&) { surrogates.push_back(id); }};
  SteadyTime now = SteadyClock::now();

  std::uint32_t count(RejectReason r) const { return picture.rejections()[static_cast<std::size_t>(r)]; }
};

TEST_F(PictureTest, EachBadSampleIsRejectedForItsReasonAndTheTrackKeepsItsLastValidState) {
  ASSERT_FALSE(picture.offer(sample("A", 10.0), now));
  dds::StateMessage nan = sample("A", 20.0);
  nan.state.x_m = std::numeric_limits<real>::quiet_NaN();
  EXPECT_EQ(picture.offer(nan, now), RejectReason::NotFinite);
  dds::StateMessage light = sample("A", 20.0);
  light.state.mass_kg = -5.0f;
  EXPECT_EQ(picture.offer(light, now), RejectReason::OutOfRange);
  EXPECT_EQ(picture.offer(sample("A", 5.0), now), RejectReason::TimeBackwards);
  EXPECT_EQ(picture.offer(sample("A", 20.0, "OTHER"), now), RejectReason::CallsignChanged);
  dds::StateMessage bad_role = sample("B", 20.0);
  bad_role.role_code = 9;
  EXPECT_EQ(picture.offer(bad_role, now), RejectReason::Malformed);
  EXPECT_EQ(picture.offer(sample("", 20.0), now), RejectReason::Malformed);

  EXPECT_EQ(count(RejectReason::NotFinite), 1u);
  EXPECT_EQ(count(RejectReason::OutOfRange), 1u);
  EXPECT_EQ(count(RejectReason::TimeBackwards), 1u);
  EXPECT_EQ(count(RejectReason::CallsignChanged), 1u);
  EXPECT_EQ(count(RejectReason::Malformed), 2u);
  const std::vector<Track> active = picture.take_active(now, 1s);
  ASSERT_EQ(active.size(), 1u);
  EXPECT_EQ(active[0].id, "A");
  EXPECT_EQ(active[0].time_s, 10.0);
  EXPECT_EQ(active[0].state.mass_kg, 60000.0f);
  EXPECT_EQ(active[0].callsign, "A");
  EXPECT_TRUE(active[0].rejected_since_taken);
  // Taken: the flag is cleared for the next update.
  EXPECT_FALSE(picture.take_active(now, 1s)[0].rejected_since_taken);
}

TEST_F(PictureTest, ARejectionIsLoggedOncePerAircraftAndReasonButCountedEveryTime) {
  ASSERT_FALSE(picture.offer(sample("A", 10.0), now));
  ASSERT_FALSE(picture.offer(sample("B", 10.0), now));
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(picture.offer(sample("A", 1.0), now), RejectReason::TimeBackwards);
    EXPECT_EQ(picture.offer(sample("B", 1.0), now), RejectReason::TimeBackwards);
  }
  EXPECT_EQ(count(RejectReason::TimeBackwards), 10u);
  ASSERT_EQ(logged.size(), 2u);
  EXPECT_EQ(logged[0].id, "A");
  EXPECT_EQ(logged[1].id, "B");
}

TEST_F(PictureTest, SamplesFarBehindThePictureAreStale) {
  ASSERT_FALSE(picture.offer(sample("A", 100.0), now));
  EXPECT_EQ(picture.offer(sample("B", 100.0 - 21.0), now), RejectReason::Stale);  // limit 20 s
  EXPECT_FALSE(picture.offer(sample("C", 100.0 - 19.0), now));
  EXPECT_EQ(count(RejectReason::Stale), 1u);
}

// The next run of a source (a new writer) may begin at an earlier time: its samples are
// stale against the clock the last run set while that run's writer is live, and set the
// clock once it is silent (source_clock.hpp), whatever is left in the picture.
TEST_F(PictureTest, ASourceThatStartsOverSetsTheClockOnceTheLastRunIsSilent) {
  dds::StateMessage a = sample("A", 380.0);
  a.writer = "run1";
  ASSERT_FALSE(picture.offer(a, now));
  dds::StateMessage c = sample("C", 0.0);
  c.writer = "run2";
  EXPECT_EQ(picture.offer(c, now), RejectReason::Stale);  // run 1 is live
  // Run 1 silent for longer than the staleness limit (20 s at rate 1): run 2 sets the clock.
  c.time_s = 21.0;
  EXPECT_FALSE(picture.offer(c, now + 21s));
  EXPECT_EQ(count(RejectReason::Stale), 1u);
  EXPECT_NEAR(*picture.clock_now_s(now + 21s), 21.0, 1e-6);
}

// A lockstep source killed before it disposed of its aircraft (SIGKILL) leaves them behind,
// ahead in time; when it starts again, its samples are rejected against them (going back in
// time, or stale for a new id) and held. The new run's first frame drops the old tracks and
// admits the held samples, so that frame is complete.
TEST(PictureRestart, ANewRunDropsTheKilledRunsTracksAndAdmitsItsHeldSamples) {
  AircraftTypes types{""};
  PictureSettings settings;
  settings.hold_for_restart = true;
  TrafficPicture picture(settings, [&](const std::string& t) { return types.resolve(t); });
  const SteadyTime now = SteadyClock::now();
  ASSERT_FALSE(picture.offer(sample("A", 50.0), now));  // the killed run's last samples
  ASSERT_FALSE(picture.offer(sample("B", 50.0), now));
  // The new run, before its first frame: A goes back in time, C is new and stale against
  // the picture's 50 s, and E is not in the frame.
  EXPECT_EQ(picture.offer(sample("A", 0.0), now), RejectReason::TimeBackwards);
  EXPECT_EQ(picture.offer(sample("C", 0.0), now), RejectReason::Stale);
  EXPECT_EQ(picture.offer(sample("E", 0.0), now), RejectReason::Stale);
  EXPECT_FALSE(picture.wait_for_frame({"A", "C"}, 0.0, now));
  const RunRestart r = picture.restart_run({"A", "C"}, 0.0);
  EXPECT_EQ(r.dropped, 2u);   // A and B at 50 s
  EXPECT_EQ(r.admitted, 2u);  // A and C
  EXPECT_TRUE(picture.wait_for_frame({"A", "C"}, 0.0, now));
  const std::vector<Track> frame = picture.take_frame({"A", "C"}, 0.0);
  ASSERT_EQ(frame.size(), 2u);
  EXPECT_EQ(frame[0].id, "A");
  EXPECT_EQ(frame[1].id, "C");
  EXPECT_EQ(picture.size(), 2u);
  // The run's own tracks stay, and held samples are admitted once.
  const RunRestart again = picture.restart_run({"A", "C"}, 0.0);
  EXPECT_EQ(again.dropped, 0u);
  EXPECT_EQ(again.admitted, 0u);
  // The run goes on: its next samples are accepted against the admitted ones.
  EXPECT_FALSE(picture.offer(sample("A", 10.0), now));
  EXPECT_FALSE(picture.offer(sample("C", 10.0), now));
}

// Without hold_for_restart (real time) nothing is held: a restart only drops tracks.
TEST_F(PictureTest, OnlyALockstepPictureHoldsRejectedSamplesForARestart) {
  ASSERT_FALSE(picture.offer(sample("A", 50.0), now));
  EXPECT_EQ(picture.offer(sample("A", 0.0), now), RejectReason::TimeBackwards);
  const RunRestart r = picture.restart_run({"A"}, 0.0);
  EXPECT_EQ(r.dropped, 1u);
  EXPECT_EQ(r.admitted, 0u);
  EXPECT_EQ(picture.size(), 0u);
}

TEST_F(PictureTest, AnUnknownTypeIsFlownOnAFlaggedSurrogateNeverRejected) {
  dds::StateMessage m = sample("U", 10.0);
  m.icao_type = "ZZZZ";
  EXPECT_FALSE(picture.offer(m, now));
  EXPECT_FALSE(picture.offer(sample("K", 10.0), now));
  const std::vector<Track> active = picture.take_active(now, 1s);
  ASSERT_EQ(active.size(), 2u);
  EXPECT_TRUE(active[0].type.surrogate);
  EXPECT_EQ(active[0].type.model_type, "A320");
  EXPECT_FALSE(active[0].type.reason.empty());
  EXPECT_FALSE(active[1].type.surrogate);
  EXPECT_EQ(surrogates, std::vector<std::string>{"U"});
}

TEST_F(PictureTest, ActiveAircraftComeInFirstSeenOrderAndSilentOnesLeave) {
  ASSERT_FALSE(picture.offer(sample("Z", 10.0), now));
  ASSERT_FALSE(picture.offer(sample("A", 10.0), now + 10ms));
  ASSERT_FALSE(picture.offer(sample("M", 10.0), now + 20ms));
  ASSERT_FALSE(picture.offer(sample("Z", 20.0), now + 500ms));
  std::vector<Track> active = picture.take_active(now + 500ms, 1s);
  ASSERT_EQ(active.size(), 3u);
  EXPECT_EQ(active[0].id, "Z");
  EXPECT_EQ(active[1].id, "A");
  EXPECT_EQ(active[2].id, "M");
  active = picture.take_active(now + 1400ms, 1s);  // A and M silent for 1.38 s
  ASSERT_EQ(active.size(), 1u);
  EXPECT_EQ(active[0].id, "Z");
  picture.remove("Z");
  EXPECT_TRUE(picture.take_active(now + 1400ms, 1s).empty());
}

TEST_F(PictureTest, AFrameTakesItsAircraftInTheSourcesOrder) {
  ASSERT_FALSE(picture.offer(sample("WEST", 10.0), now));
  ASSERT_FALSE(picture.offer(sample("EAST", 10.0), now));
  ASSERT_FALSE(picture.offer(sample("LATE", 0.0), now));
  EXPECT_FALSE(picture.wait_for_frame({"EAST", "WEST", "LATE"}, 10.0, SteadyClock::now() + 10ms));
  const std::vector<Track> f = picture.take_frame({"EAST", "WEST", "LATE"}, 10.0);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].id, "EAST");
  EXPECT_EQ(f[1].id, "WEST");
  ASSERT_FALSE(picture.offer(sample("LATE", 10.0), now));
  EXPECT_TRUE(picture.wait_for_frame({"EAST", "WEST", "LATE"}, 10.0, SteadyClock::now() + 10ms));
}

}  // namespace
}  // namespace tma::service
