// The traffic picture's rules against a bad source (issue 22), no DDS: samples are judged
// against the service's clock (future / stale), one source's clock cannot move it, per-source
// limits on aircraft held and new ids, an id held by another source, plausibility by phase
// of flight, callsigns first seen empty, escaped log text, and the optimiser's priority.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "service/aircraft_types.hpp"
#include "service/log_text.hpp"
#include "service/priority.hpp"
#include "service/source_clock.hpp"
#include "service/traffic_picture.hpp"

namespace tma::service {
namespace {

using namespace std::chrono_literals;

dds::StateMessage sample(const std::string& id, double t, const std::string& writer) {
  dds::StateMessage m;
  m.id = id;
  m.callsign = id.substr(0, 8);
  m.icao_type = "A320";
  m.time_s = t;
  m.writer = writer;
  m.state = AircraftState{1000.0f, 2000.0f, 3000.0f, 120.0f, 1.0f, 60000.0f};
  return m;
}

class SourcesTest : public ::testing::Test {
 protected:
  static PictureSettings settings() {
    PictureSettings p;
    p.rate = 10.0;  // 10 source seconds per wall second; stale and future after 20 s
    p.sources.max_aircraft = 5;
    p.sources.new_ids_per_s = 1.0;
    return p;
  }
  AircraftTypes types{""};
  std::vector<std::string> over;
  std::vector<std::string> logged;
  TrafficPicture picture{settings(), [this](const std::string& t) { return types.resolve(t); },
                         [this](const std::string& id, RejectReason, const std::string&) { logged.push_back(id); },
                         {}, [this](const std::string& s, const std::string&) { over.push_back(s); }};
  SteadyTime t0 = SteadyClock::now();

  std::uint32_t count(RejectReason r) const { return picture.rejections()[static_cast<std::size_t>(r)]; }
  /// The plant: `n` aircraft at source time 10 k at wall time k / rate.
  void plant_cycle(int k, int n = 3) {
    for (int i = 0; i < n; ++i) {
      ASSERT_FALSE(picture.offer(sample("P" + std::to_string(i), 10.0 * k, "plant"), t0 + k * 1s)) << k;
    }
  }
};

TEST_F(SourcesTest, ASampleFromTheFutureIsRejectedAndNeverMovesTheClock) {
  plant_cycle(0);
  EXPECT_EQ(picture.offer(sample("BAD", 1e12, "other"), t0 + 500ms), RejectReason::Future);
  for (int k = 1; k < 10; ++k) plant_cycle(k);  // none stale
  EXPECT_EQ(count(RejectReason::Future), 1u);
  EXPECT_EQ(count(RejectReason::Stale), 0u);
  EXPECT_NEAR(*picture.clock_now_s(t0 + 9s), 90.0, 1e-6);
  // The same sample from the plant's own writer is future too, and does not move its clock.
  EXPECT_EQ(picture.offer(sample("P0", 1e12, "plant"), t0 + 9500ms), RejectReason::Future);
  plant_cycle(10);
  EXPECT_EQ(picture.take_active(t0 + 10s, 2s).size(), 3u);
}

TEST_F(SourcesTest, ASourceWhoseClockRunsAnHourAheadIsFutureAndOthersStayFresh) {
  plant_cycle(0);
  for (int k = 1; k < 40; ++k) {
    plant_cycle(k);
    EXPECT_EQ(picture.offer(sample("AHEAD", 10.0 * k + 3600.0, "ahead"), t0 + k * 1s), RejectReason::Future);
  }
  EXPECT_EQ(count(RejectReason::Future), 39u);
  EXPECT_EQ(count(RejectReason::Stale), 0u);
  const std::vector<SourceStats> stats = picture.source_stats(t0 + 40s);
  ASSERT_EQ(stats.size(), 2u);
  EXPECT_EQ(stats[0].source, "ahead");
  EXPECT_EQ(stats[0].future, 39u);
  EXPECT_EQ(stats[1].rejected, 0u);
}

// The only source's clock jumps for good (a feed restarted on another epoch): once half its
// window of samples carries the new clock it is followed; until then its samples are future.
TEST(SourceClock, TheOnlySourcesJumpIsFollowedAfterHalfAWindow) {
  SourceClock clock(SourceClock::Settings{1.0, 20.0, 20.0, 5s});
  const SourceClock::Time t0 = SourceClock::Time::clock::now();
  const int n = static_cast<int>(SourceClock::kOffsetWindow);
  for (int k = 0; k < n; ++k) EXPECT_EQ(clock.observe("s", 100.0 + k, t0 + k * 1s, true), SourceClock::Verdict::Ok);
  int future = 0;
  for (int k = n; k < n + 20; ++k) {
    if (clock.observe("s", 100.0 + k + 3600.0, t0 + k * 1s, true) == SourceClock::Verdict::Future) ++future;
  }
  EXPECT_EQ(future, n / 2 + 1);  // 8 of 15: the median moves with the eighth
  EXPECT_NEAR(*clock.now_s(t0 + (n + 20) * 1s), 100.0 + n + 20 + 3600.0, 1.0);
}

TEST(SourceClock, InLockstepTheFrameTimeIsTheReference) {
  SourceClock clock(SourceClock::Settings{});
  const SourceClock::Time t0 = SourceClock::Time::clock::now();
  clock.set_frame_time(100.0);
  EXPECT_EQ(clock.observe("s", 110.0, t0, true), SourceClock::Verdict::Ok);
  EXPECT_EQ(clock.observe("s", 1e12, t0, true), SourceClock::Verdict::Future);
  EXPECT_EQ(clock.observe("s", 50.0, t0, true), SourceClock::Verdict::Stale);
  EXPECT_EQ(*clock.now_s(t0), 100.0);
}

TEST_F(SourcesTest, ASourceOverItsAircraftLimitIsCutThereAndReportedOnce) {
  plant_cycle(0);
  for (int i = 0; i < 8; ++i) {
    const std::optional<RejectReason> r = picture.offer(sample("F" + std::to_string(i), 0.0, "flood"), t0);
    if (i < 5) EXPECT_FALSE(r) << i;
    else EXPECT_EQ(r, RejectReason::SourceLimit) << i;
  }
  EXPECT_EQ(over, std::vector<std::string>{"flood"});
  EXPECT_TRUE(logged.empty());  // the source is logged once, not every id
  EXPECT_EQ(count(RejectReason::SourceLimit), 3u);
  EXPECT_EQ(picture.sources_over_limit(), 1u);
  // The plant's new aircraft are still taken, and the flood's are flagged for the service.
  EXPECT_FALSE(picture.offer(sample("NEW", 0.0, "plant"), t0));
  int flagged = 0;
  for (const Track& t : picture.take_active(t0, 2s)) {
    EXPECT_EQ(t.source_over_limit, t.source == "flood") << t.id;
    flagged += t.source_over_limit ? 1 : 0;
  }
  EXPECT_EQ(flagged, 5);
}

TEST_F(SourcesTest, NewIdsFasterThanTheRateAfterTheBurstAreRejected) {
  // Burst of 5 (max_aircraft), then 1 per source second (0.1 s wall at rate 10).
  for (int i = 0; i < 4; ++i) ASSERT_FALSE(picture.offer(sample("R" + std::to_string(i), 0.0, "r"), t0));
  picture.remove("R0");
  picture.remove("R1");
  ASSERT_FALSE(picture.offer(sample("R4", 0.0, "r"), t0));
  EXPECT_EQ(picture.offer(sample("R5", 0.0, "r"), t0), RejectReason::SourceLimit);  // no token left
  EXPECT_EQ(picture.sources_over_limit(), 1u);
}

// A flood whose samples reach the service late (behind its clock: stale) spends its rate
// all the same: its new ids are counted, and it goes over its limit like a punctual flood.
// Before, its tokens were kept, and after a stall of the reader such a source came back
// trusted with a full burst (issue 22: 57 of a flood's aircraft advised in one update).
TEST_F(SourcesTest, NewIdsArrivingStaleSpendTheRateToo) {
  plant_cycle(0);
  plant_cycle(5);  // the service's clock at 50 s
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(picture.offer(sample("S" + std::to_string(i), 10.0, "late"), t0 + 5s), RejectReason::Stale) << i;
  }
  EXPECT_EQ(picture.sources_over_limit(), 0u);  // its 5 at once, spent
  EXPECT_EQ(picture.offer(sample("S5", 10.0, "late"), t0 + 5s), RejectReason::Stale);
  EXPECT_EQ(over, std::vector<std::string>{"late"});  // reported once
  EXPECT_EQ(picture.sources_over_limit(), 1u);
  // From now on its new ids take the cheap path, on time or not; the plant is untouched.
  EXPECT_EQ(picture.offer(sample("S6", 50.0, "late"), t0 + 5s), RejectReason::SourceLimit);
  EXPECT_NO_FATAL_FAILURE(plant_cycle(6));
}

TEST_F(SourcesTest, AnIdHeldByALiveSourceIsNotTakenByAnother) {
  plant_cycle(0);
  EXPECT_EQ(picture.offer(sample("P0", 5.0, "other"), t0 + 500ms), RejectReason::OtherSource);
  // The owner silent for longer than the staleness limit (2 s wall at rate 10): handed over.
  EXPECT_FALSE(picture.offer(sample("P0", 30.0, "other"), t0 + 3s));
  EXPECT_EQ(picture.take_active(t0 + 3s, 2s).at(0).source, "other");
}

TEST_F(SourcesTest, ValuesAbsurdForAnAircraftInItsPhaseOfFlightAreImplausible) {
  dds::StateMessage low = sample("LOW", 0.0, "s");
  low.state.z_m = -400.0f;  // inside the absolute [-500, 20000] m, 2.2 km from the airport
  EXPECT_EQ(picture.offer(low, t0), RejectReason::Implausible);
  dds::StateMessage fast = sample("FAST", 0.0, "s");
  fast.state.tas_mps = 345.0f;  // an A320 at 3,000 m: at most (0.78 + 0.15) a, 306 m/s
  EXPECT_EQ(picture.offer(fast, t0), RejectReason::Implausible);
  dds::StateMessage far = sample("FAR", 0.0, "s");
  far.state.x_m = 40000.0f;
  far.state.z_m = -400.0f;  // 40 km out the floor is -500 m (terrain falling away)
  EXPECT_FALSE(picture.offer(far, t0));
}

TEST_F(SourcesTest, AnInfiniteExitBearingIsRejected) {
  dds::StateMessage d = sample("DEP", 0.0, "s");
  d.role = Role::Departure;
  d.role_code = 1;
  d.intent.desired_bearing_rad = std::numeric_limits<real>::infinity();
  EXPECT_EQ(picture.offer(d, t0), RejectReason::NotFinite);
  d.intent.desired_bearing_rad = std::numeric_limits<real>::quiet_NaN();  // not known: the runway heading
  EXPECT_FALSE(picture.offer(d, t0));
}

TEST_F(SourcesTest, ATrackFirstSeenWithoutACallsignTakesTheFirstItGetsOnce) {
  dds::StateMessage m = sample("ANON", 0.0, "s");
  m.callsign = "";
  ASSERT_FALSE(picture.offer(m, t0));
  m.callsign = "BAW12";
  m.time_s = 10.0;
  ASSERT_FALSE(picture.offer(m, t0 + 1s));
  m.callsign = "IMPOSTR";
  m.time_s = 20.0;
  EXPECT_EQ(picture.offer(m, t0 + 2s), RejectReason::CallsignChanged);
  m.callsign = "";  // not transmitted this time: accepted, the track keeps BAW12
  ASSERT_FALSE(picture.offer(m, t0 + 2s));
  EXPECT_EQ(picture.take_active(t0 + 2s, 2s).at(0).callsign, "BAW12");
}

// Sources heard at start-up (within probation_s / 10) are trusted at once; one that joins
// later is on probation for probation_s (30 s source time: 3 s wall at rate 10): heard, not
// advised; so is a source bringing new ids faster than a real feed.
TEST_F(SourcesTest, ASourceJoiningLaterIsOnProbationForAWhile) {
  plant_cycle(0);
  ASSERT_FALSE(picture.offer(sample("P9", 0.0, "early"), t0 + 200ms));  // within the start-up window
  ASSERT_FALSE(picture.offer(sample("L0", 30.0, "late"), t0 + 3s));
  const auto probation = [&](SteadyTime now) {
    std::map<std::string, bool> p;
    for (const Track& t : picture.take_active(now, 10s)) p[t.source] = t.source_on_probation;
    return p;
  };
  std::map<std::string, bool> p = probation(t0 + 3s);
  EXPECT_FALSE(p["plant"]);
  EXPECT_FALSE(p["early"]);
  EXPECT_TRUE(p["late"]);
  EXPECT_FALSE(probation(t0 + 6500ms)["late"]);
  // 'early', trusted, then brings 4 new ids in a second (its limits allow 5 at once).
  for (int i = 0; i < 4; ++i) {
    ASSERT_FALSE(picture.offer(sample("E" + std::to_string(i), 60.0, "early"), t0 + 6s + i * 100ms));
  }
  EXPECT_TRUE(probation(t0 + 6600ms)["early"]);
  EXPECT_FALSE(probation(t0 + 12s)["early"]);  // the count has decayed below half the burst
}

// A flood spread thin enough that each source stays within its rate and out of probation
// (issue 22: fifty writers, each trickling new ids after a stall of the reader) brings ids
// that are never heard again: once-heard tracks of a source that has more of them than
// confirmed ones (beyond half its burst) are not advised until a second sample confirms
// them. A real feed's new aircraft, a few beside many confirmed ones, are advised at once.
TEST_F(SourcesTest, OnceHeardIdsOfASourceOfThemAreNotAdvisedUntilConfirmed) {
  plant_cycle(0);
  ASSERT_FALSE(picture.offer(sample("G0", 0.0, "ghosts"), t0 + 200ms));  // trusted at start-up
  plant_cycle(1);
  for (int i = 1; i < 5; ++i) {  // one new id every 4 s wall: within the rate, off probation
    plant_cycle(4 * i);
    ASSERT_FALSE(picture.offer(sample("G" + std::to_string(i), 40.0 * i, "ghosts"), t0 + i * 4s)) << i;
  }
  ASSERT_FALSE(picture.offer(sample("NEW", 160.0, "plant"), t0 + 16s));  // the plant's new aircraft
  const auto flags = [&](SteadyTime now) {
    std::map<std::string, std::pair<bool, bool>> f;  // id -> (on probation, unconfirmed)
    for (const Track& t : picture.take_active(now, 20s)) f[t.id] = {t.source_on_probation, t.unconfirmed};
    return f;
  };
  std::map<std::string, std::pair<bool, bool>> f = flags(t0 + 16s);
  for (int i = 0; i < 5; ++i) {
    const std::string g = "G" + std::to_string(i);
    EXPECT_FALSE(f[g].first) << g;  // probation alone lets them through
    EXPECT_TRUE(f[g].second) << g;
  }
  for (const char* p : {"P0", "P1", "P2", "NEW"}) EXPECT_FALSE(f[p].second) << p;
  // A second sample confirms a track of the ghost source; the rest stay unconfirmed.
  ASSERT_FALSE(picture.offer(sample("G4", 170.0, "ghosts"), t0 + 17s));
  f = flags(t0 + 17s);
  EXPECT_FALSE(f["G4"].second);
  EXPECT_TRUE(f["G3"].second);
}

// A states reader starved by a flood leaves a good feed's aircraft silent for a while: its
// confirmed tracks are still taken, marked coasting, until the coasting limit; a once-heard
// track, and the tracks of a source on probation, are not.
TEST_F(SourcesTest, ConfirmedTracksOfATrustedSourceCoastThroughASilenceUntilTheLimit) {
  plant_cycle(0);
  plant_cycle(1);
  ASSERT_FALSE(picture.offer(sample("ONCE", 10.0, "plant"), t0 + 1s));
  ASSERT_FALSE(picture.offer(sample("L0", 10.0, "late"), t0 + 1s));
  ASSERT_FALSE(picture.offer(sample("L0", 12.0, "late"), t0 + 1200ms));  // on probation until t0 + 4 s
  const auto taken = [&](SteadyTime now, std::chrono::nanoseconds coast) {
    std::map<std::string, bool> c;  // id -> coasting
    for (const Track& t : picture.take_active(now, 2s, coast)) c[t.id] = t.coasting;
    return c;
  };
  EXPECT_TRUE(taken(t0 + 3500ms, 0s).empty());  // no coasting: all silent beyond 2 s
  const std::map<std::string, bool> coasting = taken(t0 + 3500ms, 4s);
  EXPECT_EQ(coasting, (std::map<std::string, bool>{{"P0", true}, {"P1", true}, {"P2", true}}));
  EXPECT_TRUE(taken(t0 + 5500ms, 4s).empty());  // silent for 4.5 s: beyond the limit
  // Heard again: taken as heard, not coasting.
  plant_cycle(6);
  EXPECT_FALSE(taken(t0 + 6s, 4s).at("P0"));
}

// A feed restarted (a new writer) after its last run disposed of every aircraft is the only
// source with traffic: trusted at once, not put on probation.
TEST_F(SourcesTest, ASourceJoiningAnEmptyPictureIsTrustedAtOnce) {
  plant_cycle(0);
  for (int i = 0; i < 3; ++i) picture.remove("P" + std::to_string(i));
  ASSERT_FALSE(picture.offer(sample("P0", 50.0, "plant-run-2"), t0 + 5s));
  EXPECT_FALSE(picture.take_active(t0 + 5s, 2s).at(0).source_on_probation);
}

TEST(LogText, NonPrintableBytesAreEscaped) {
  EXPECT_EQ(log_text("BAW12"), "BAW12");
  EXPECT_EQ(log_text("A\x1b[2J\n"), "A\\x1b[2J\\x0a");
  EXPECT_EQ(log_text("a\\b"), "a\\\\b");
  EXPECT_EQ(log_text(std::string("\xff\x00", 2)), "\\xff\\x00");
}

TEST(Priority, NearTheRunwayAndNearEachOtherFirstInFirstSeenOrder) {
  std::vector<AircraftState> s;
  const auto at = [](real x, real y) { return AircraftState{x, y, 1000.0f, 100.0f, 0.0f, 60000.0f}; };
  s.push_back(at(45000.0f, 0.0f));   // 0: far, alone
  s.push_back(at(3000.0f, 0.0f));    // 1: near the runway
  s.push_back(at(20000.0f, 20000.0f));  // 2 and 3 close to each other
  s.push_back(at(20500.0f, 20000.0f));
  s.push_back(at(-40000.0f, -30000.0f));  // 4: far, alone
  EXPECT_EQ(choose_for_optimiser(s, 3, 0.0, 0.0), (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_EQ(choose_for_optimiser(s, 5, 0.0, 0.0).size(), 5u);
}

}  // namespace
}  // namespace tma::service
