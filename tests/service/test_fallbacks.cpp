// Fallback advisories (no DDS): a previous plan shifts one step per update and runs out after
// H; with none the aircraft holds heading, altitude and speed; fallbacks and predicted
// conflicts are flagged.
#include <gtest/gtest.h>

#include <cmath>

#include "adapters/config/airport_config.hpp"
#include "core/performance.hpp"
#include "service/advisory_builder.hpp"
#include "service/conflict_probe.hpp"
#include "service/plan_book.hpp"

namespace tma::service {
namespace {

std::vector<Control> plan(int h) {
  std::vector<Control> c;
  for (int k = 0; k < h; ++k) c.push_back(Control{0.1f * static_cast<real>(k), 0.0f, 0.0f});
  return c;
}

TEST(PlanBook, APlanShiftsOneStepPerUpdateRepeatingItsLastControl) {
  PlanBook book;
  book.record("A", 10, 100.0, plan(6));
  const auto same = book.shifted("A", 10);
  ASSERT_TRUE(same);
  EXPECT_FLOAT_EQ((*same)[0].throttle, 0.0f);
  const auto one = book.shifted("A", 11);
  ASSERT_TRUE(one);
  ASSERT_EQ(one->size(), 6u);
  EXPECT_FLOAT_EQ((*one)[0].throttle, 0.1f);
  EXPECT_FLOAT_EQ((*one)[4].throttle, 0.5f);
  EXPECT_FLOAT_EQ((*one)[5].throttle, 0.5f);
  EXPECT_TRUE(book.shifted("A", 15));
  EXPECT_FALSE(book.shifted("A", 16));  // used up: hold
  EXPECT_FALSE(book.shifted("B", 11));
  book.keep_only({"B"});
  EXPECT_FALSE(book.shifted("A", 11));
}

// A track not heard since its sample at 120 s flies its advice from there: the plan solved
// from 100 s moved on two steps of 10 s.
TEST(PlanBook, AnAircraftNotHeardFliesItsPlanFromItsLastSamplesTime) {
  PlanBook book;
  book.record("A", 10, 100.0, plan(6));
  const auto from = book.flown_from("A", 120.0, 10.0);
  ASSERT_TRUE(from);
  EXPECT_FLOAT_EQ((*from)[0].throttle, 0.2f);
  EXPECT_FLOAT_EQ((*from)[5].throttle, 0.5f);
  EXPECT_FLOAT_EQ((*book.flown_from("A", 119.6, 10.0))[0].throttle, 0.2f);  // the source's rounding
  EXPECT_FALSE(book.flown_from("A", 90.0, 10.0));   // before the plan
  EXPECT_FALSE(book.flown_from("A", 160.0, 10.0));  // used up
  EXPECT_FALSE(book.flown_from("B", 120.0, 10.0));
}

class BuilderTest : public ::testing::Test {
 protected:
  Airport airport = config::load_airport_config(std::string(TMA_SOURCE_DIR) + "/config/airports/report_tma.yaml");
  ModelSettings model;
  WindSettings calm = [] {
    WindSettings w;
    w.kind = WindKind::None;
    return w;
  }();
  AdvisoryBuilder builder{model, {a320_performance()}, airport.runway("27").frame(), "27", calm};

  real hold_throttle(const Track& t) const { return builder.hold(t).front().throttle; }
  Track cruising(const std::string& id, real x_m) const {
    Track t;
    t.id = id;
    t.callsign = id;
    t.role = Role::Departure;
    t.time_s = 100.0;
    t.state = AircraftState{x_m, 0.0f, 3000.0f, 120.0f, 0.0f, 65000.0f};
    t.type.model_type = "A320";
    return t;
  }
};

TEST_F(BuilderTest, HoldKeepsHeadingAltitudeAndSpeed) {
  const Track t = cruising("A", 0.0f);
  const std::vector<Control> hold = builder.hold(t);
  ASSERT_EQ(hold.size(), static_cast<std::size_t>(model.horizon));
  EXPECT_GT(hold[0].throttle, 0.0f);
  EXPECT_LT(hold[0].throttle, 1.0f);
  EXPECT_EQ(hold[0].bank_rad, 0.0f);
  EXPECT_EQ(hold[0].climb_rad, 0.0f);
  const dds::AdvisoryMessage a = builder.fallback(t, hold, dds::PlanSource::Hold, 7);
  EXPECT_TRUE(a.flags.fallback);
  EXPECT_EQ(a.plan_source, dds::PlanSource::Hold);
  EXPECT_EQ(a.update, 7u);
  ASSERT_EQ(a.trajectory.size(), hold.size());
  const AircraftState& end = a.trajectory.back().state;
  EXPECT_NEAR(end.z_m, 3000.0f, 0.5f);
  EXPECT_NEAR(end.tas_mps, 120.0f, 1.0f);  // thrust balances drag
  EXPECT_NEAR(end.chi_rad, 0.0f, 1e-6f);
  EXPECT_NEAR(a.terms.heading_deg, 90.0, 1e-4);
  EXPECT_NEAR(a.terms.altitude_ft, 3000.0 / 0.3048, 2.0);
  EXPECT_NEAR(a.terms.speed_kt, 120.0 / 0.514444, 2.0);
  EXPECT_NEAR(a.terms.vertical_rate_fpm, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(a.trajectory[0].time_s, 110.0);
  EXPECT_GT(a.trajectory[0].thrust_n, 0.0);
}

// A late or coasting track is flown on with the model (common_instant.hpp): the hold's
// controls, in the forecast wind (calm here), for the gap; its advisory says it coasted.
TEST_F(BuilderTest, ALateTrackIsFlownOnHoldingForTheGapAndACoastedOneIsFlagged) {
  Track t = cruising("A", 1000.0f);
  const AircraftState on = builder.dead_reckoned(t, 7.5, 3);
  EXPECT_NEAR(on.x_m, 1000.0f + 120.0f * 7.5f, 2.0f);  // east (chi 0) at its airspeed
  EXPECT_NEAR(on.y_m, 0.0f, 1e-3f);
  EXPECT_NEAR(on.z_m, 3000.0f, 0.5f);
  EXPECT_NEAR(on.tas_mps, 120.0f, 0.5f);
  EXPECT_NEAR(on.chi_rad, 0.0f, 1e-6f);
  EXPECT_LT(on.mass_kg, t.state.mass_kg);  // it burnt fuel on the way
  // Following its advice, a left bank, it turns left (north) instead of flying straight on.
  const std::vector<Control> left(6, Control{hold_throttle(t), 20.0f * kDegToRad, 0.0f});
  const AircraftState turned = builder.dead_reckoned(t, 20.0, 3, left);
  EXPECT_GT(turned.chi_rad, 0.1f);
  EXPECT_GT(turned.y_m, 100.0f);
  EXPECT_LT(turned.x_m, on.x_m + 120.0f * 12.5f);
  EXPECT_FALSE(builder.fallback(t, builder.hold(t), dds::PlanSource::Hold, 3).flags.coasted);
  t.coasting = true;
  EXPECT_TRUE(builder.fallback(t, builder.hold(t), dds::PlanSource::Hold, 3).flags.coasted);
}

TEST_F(BuilderTest, PredictedConflictsAreFlaggedOnBothAircraft) {
  std::vector<dds::AdvisoryMessage> adv;
  for (auto [id, x] : {std::pair<const char*, real>{"A", 0.0f}, {"B", 2000.0f}, {"C", 60000.0f}}) {
    const Track t = cruising(id, x);
    adv.push_back(builder.fallback(t, builder.hold(t), dds::PlanSource::Hold, 1));
  }
  EXPECT_EQ(mark_predicted_conflicts(adv, model.separation), 2);
  EXPECT_TRUE(adv[0].flags.predicted_conflict);
  EXPECT_TRUE(adv[1].flags.predicted_conflict);
  EXPECT_FALSE(adv[2].flags.predicted_conflict);
}

}  // namespace
}  // namespace tma::service
