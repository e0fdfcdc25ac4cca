// The live display's book without DDS: states, advisories and statuses as the readers hand
// them over, and the frames the feed makes of them.
#include <gtest/gtest.h>

#include "live_book.hpp"

namespace tma::display {
namespace {

using Clock = LiveBook::Clock;
using namespace std::chrono_literals;

dds::StateMessage state(const std::string& id, double time_s, double x_m) {
  dds::StateMessage s;
  s.id = id;
  s.callsign = id + "X";
  s.icao_type = "A320";
  s.role = Role::Departure;
  s.time_s = time_s;
  s.state.x_m = static_cast<real>(x_m);
  s.state.z_m = 3000;
  s.state.tas_mps = 120;
  s.state.chi_rad = 0;  // east
  return s;
}

dds::StatusMessage status(std::uint32_t update, bool deadline_met) {
  dds::StatusMessage s;
  s.update = update;
  s.picture_time_s = 10.0 * update;
  s.solve_ms = 42;
  s.budget_ms = 250;
  s.deadline_met = deadline_met;
  s.active_aircraft = 2;
  s.backend = "cpu";
  s.rejected.stale = 3;
  return s;
}

TEST(LiveBook, FramesCarryStatesAdviceStatusAndConflicts) {
  LiveBook book(SeparationMinima{}, 5s, 6, 10);
  const auto t0 = Clock::now();
  book.on_state(state("A", 0, -9000), t0);
  book.on_state(state("A", 10, -7800), t0);  // 1.2 km in 10 s: 120 m/s over the ground
  dds::StateMessage b = state("B", 10, 9000);
  b.state.chi_rad = static_cast<real>(kPi);  // west, head on
  book.on_state(std::move(b), t0);
  dds::AdvisoryMessage adv;
  adv.id = "A";
  adv.terms = {90, 10000, 250, 0};
  adv.flags.fallback = true;
  adv.landing.number = 2;
  adv.landing.runway = "27";
  adv.landing.delay_s = 84.0;
  adv.landing.priority = SequencePriority::LowFuel;
  for (int k = 1; k <= 6; ++k) {
    dds::PlanStepMessage p;
    p.time_s = 10 + 10.0 * k;
    p.state.x_m = static_cast<real>(-7800 + 1200 * k);
    p.state.z_m = 3000;
    adv.trajectory.push_back(p);
  }
  book.on_advisory(std::move(adv));
  EXPECT_FALSE(book.status_pending());
  book.on_status(status(1, true));
  EXPECT_TRUE(book.status_pending());

  const DisplayFrame f = book.frame(t0);
  ASSERT_EQ(f.aircraft.size(), 2u);
  const DisplayAircraft& a = f.aircraft[0];
  EXPECT_EQ(a.callsign, "AX");
  EXPECT_NEAR(a.ground_speed_mps, 120, 1e-3);
  ASSERT_TRUE(a.advice);
  EXPECT_TRUE(a.advice->flags.fallback);
  EXPECT_EQ(a.advice->speed_kt, 250);
  EXPECT_EQ(a.advice->landing.number, 2);  // the landing slot, for the data block
  EXPECT_EQ(a.advice->landing.runway, "27");
  EXPECT_EQ(a.advice->landing.delay_s, 84.0);
  EXPECT_EQ(a.advice->landing.priority, "low_fuel");
  EXPECT_FALSE(a.dead_reckoned);  // its predicted track is the advisory's
  EXPECT_EQ(a.predicted.size(), 6u);
  EXPECT_TRUE(f.aircraft[1].dead_reckoned);  // B has no advisory
  ASSERT_TRUE(f.status);
  EXPECT_EQ(f.update, 1u);
  EXPECT_EQ(f.status->updates_seen, 1u);
  EXPECT_EQ(f.status->deadlines_met, 1u);
  ASSERT_EQ(f.status->rejected.size(), 1u);
  EXPECT_EQ(f.status->rejected[0].reason, "stale");
  EXPECT_EQ(f.conflicts.size(), 1u);  // 16.8 km apart closing at 240 m/s: inside 3 NM within 60 s
  EXPECT_FALSE(book.status_pending());

  // The next status counts a missed deadline; a frame without one keeps the update number.
  book.on_status(status(2, false));
  const DisplayFrame g = book.frame(t0);
  EXPECT_EQ(g.status->updates_seen, 2u);
  EXPECT_EQ(g.status->deadlines_met, 1u);
  EXPECT_FALSE(book.frame(t0).status);
  EXPECT_EQ(book.frame(t0).update, 2u);
}

TEST(LiveBook, AnAdvisoryOrStateAfterItsStatusFrameIsDueAtOnce) {
  LiveBook book(SeparationMinima{}, 5s, 6, 10);
  const auto t0 = Clock::now();
  book.on_state(state("A", 10, -7800), t0);
  dds::AdvisoryMessage adv;
  adv.id = "A";
  adv.update = 1;
  adv.terms = {90, 10000, 250, 0};
  book.on_advisory(dds::AdvisoryMessage(adv));
  EXPECT_FALSE(book.late_arrival());  // before its status: that status's frame takes it
  book.on_status(status(1, true));
  DisplayFrame f = book.frame(t0);
  ASSERT_TRUE(f.aircraft[0].advice);
  EXPECT_EQ(f.aircraft[0].advice->update, 1u);

  // Update 2: the status overtakes the advisory (two topics, two readers).
  book.on_status(status(2, true));
  f = book.frame(t0);
  EXPECT_EQ(f.aircraft[0].advice->update, 1u);
  adv.update = 2;
  adv.terms = {95, 11000, 240, 500};
  book.on_advisory(dds::AdvisoryMessage(adv));
  EXPECT_TRUE(book.late_arrival());
  f = book.frame(t0);
  EXPECT_FALSE(book.late_arrival());
  EXPECT_FALSE(f.status);
  EXPECT_EQ(f.update, 2u);
  EXPECT_EQ(f.aircraft[0].advice->update, 2u);
  EXPECT_EQ(f.aircraft[0].advice->heading_deg, 95);

  // The next update's advisory, before its status, is not late.
  adv.update = 3;
  book.on_advisory(dds::AdvisoryMessage(adv));
  EXPECT_FALSE(book.late_arrival());

  // A state of the framed picture's time (20 s, update 2) after its frame is; the next
  // step's is not.
  book.on_state(state("B", 30, 9000), t0);
  EXPECT_FALSE(book.late_arrival());
  book.on_state(state("C", 20, 5000), t0);
  EXPECT_TRUE(book.late_arrival());
  f = book.frame(t0);
  EXPECT_FALSE(book.late_arrival());
  EXPECT_EQ(f.aircraft.size(), 3u);
}

TEST(LiveBook, DisposedAndSilentAircraftLeaveThePicture) {
  LiveBook book(SeparationMinima{}, 5s, 6, 10);
  const auto t0 = Clock::now();
  book.on_state(state("A", 0, 0), t0);
  book.on_state(state("B", 0, 20000), t0);
  book.on_state(state("C", 0, -20000), t0 + 4s);
  book.on_state_disposed("A");  // landed: gone at once
  EXPECT_EQ(book.frame(t0 + 1s).aircraft.size(), 2u);
  // B silent 6 s (a source that died without disposing of it): gone; C heard 2 s ago: kept.
  const DisplayFrame f = book.frame(t0 + 6s);
  ASSERT_EQ(f.aircraft.size(), 1u);
  EXPECT_EQ(f.aircraft[0].id, "C");
}

TEST(LiveBook, AStatusFrameShowsTheServicesPictureTimeEvenIfTheSourceMovedOn) {
  // A late status (a loaded machine): by the time the status of the picture at 230 s comes,
  // the source has disposed of A (it left after that step) and B has its state at 240 s,
  // and C entered at 240 s. The frame shows the picture at 230 s: A and B there, not C.
  LiveBook book(SeparationMinima{}, 5s, 6, 10);
  const auto t0 = Clock::now();
  book.on_state(state("A", 230, 0), t0);
  book.on_state(state("B", 230, 10000), t0);
  book.on_state(state("B", 240, 11200), t0);
  book.on_state(state("C", 240, -20000), t0);
  book.on_state_disposed("A");
  dds::StatusMessage st = status(23, true);
  st.picture_time_s = 230;
  book.on_status(std::move(st));
  const DisplayFrame f = book.frame(t0);
  ASSERT_EQ(f.aircraft.size(), 2u);
  EXPECT_EQ(f.aircraft[0].id, "A");
  EXPECT_EQ(f.aircraft[1].id, "B");
  EXPECT_EQ(f.aircraft[1].state.x_m, 10000);  // B where it was at 230 s
  // Then A is gone; without a status each aircraft is at its latest state.
  const DisplayFrame g = book.frame(t0);
  ASSERT_EQ(g.aircraft.size(), 2u);
  EXPECT_EQ(g.aircraft[0].id, "B");
  EXPECT_EQ(g.aircraft[0].state.x_m, 11200);
  EXPECT_EQ(g.aircraft[1].id, "C");
}

}  // namespace
}  // namespace tma::display
