// The landing sequence (core/landing_sequence.hpp) on hand-made traffic: order, gaps by
// wake category, the order kept from update to update, priorities, and the estimate's
// inverse that turns a delay into a path length.
#include <gtest/gtest.h>

#include "core/landing_sequence.hpp"

namespace tma {
namespace {

constexpr real kNm = 1852.0f;
constexpr real kGateTas = 85.0f;

SequenceCandidate arrival(const std::string& id, real eta_s, WakeCategory wake = WakeCategory::Medium,
                          SequencePriority priority = SequencePriority::None, bool committed = false) {
  SequenceCandidate c;
  c.id = id;
  c.eta_s = eta_s;
  c.wake = wake;
  c.priority = priority;
  c.approach_tas_mps = kGateTas;
  c.committed = committed;
  return c;
}

std::vector<std::string> ids(const std::vector<SequenceSlot>& slots) {
  std::vector<std::string> out;
  for (const SequenceSlot& s : slots) out.push_back(s.id);
  return out;
}

TEST(WakeCategory, FromMtowByIcaoBands) {
  EXPECT_EQ(wake_category_from_mtow(1111.0f), WakeCategory::Light);      // C172
  EXPECT_EQ(wake_category_from_mtow(7000.0f), WakeCategory::Light);
  EXPECT_EQ(wake_category_from_mtow(78000.0f), WakeCategory::Medium);    // A320
  EXPECT_EQ(wake_category_from_mtow(135999.0f), WakeCategory::Medium);
  EXPECT_EQ(wake_category_from_mtow(351534.0f), WakeCategory::Heavy);    // B77W
  EXPECT_EQ(wake_category_from_mtow(575000.0f), WakeCategory::Super);    // A388
  EXPECT_FLOAT_EQ(wake_separation_m(WakeCategory::Heavy, WakeCategory::Medium), 5.0f * kNm);
  EXPECT_FLOAT_EQ(wake_separation_m(WakeCategory::Super, WakeCategory::Light), 8.0f * kNm);
  EXPECT_FLOAT_EQ(wake_separation_m(WakeCategory::Medium, WakeCategory::Heavy), 0.0f);
}

TEST(LandingSequence, FirstComeFirstServedWithTheSpacingAtTheThreshold) {
  SequencingSettings set;
  LandingSequencer seq(set);
  // Three Mediums due 300, 310 and 900 s from now: in that order; the second 3 NM x 1.15 at
  // 85 m/s behind the first (75.2 s), the third free.
  const auto slots = seq.update({arrival("C", 900), arrival("B", 310), arrival("A", 300)}, 0);
  ASSERT_EQ(ids(slots), (std::vector<std::string>{"A", "B", "C"}));
  const real gap_s = 1.15f * 5556.0f / kGateTas;
  EXPECT_FLOAT_EQ(slots[0].target_s, 300);
  EXPECT_NEAR(slots[1].target_s, 300 + gap_s, 1e-3);
  EXPECT_FLOAT_EQ(slots[2].target_s, 900);
  EXPECT_EQ(slots[2].number, 3);
}

TEST(LandingSequence, AHeavyLeaderTakesItsWakeDistanceAndOccupancyBoundsTheGap) {
  SequencingSettings set;
  LandingSequencer seq(set);
  const auto slots = seq.update({arrival("H", 300, WakeCategory::Heavy), arrival("M", 300)}, 0);
  EXPECT_NEAR(slots[1].target_s - slots[0].target_s, 1.15f * 5.0f * kNm / kGateTas, 1e-3);
  // A Medium behind a Medium at a high approach speed: the runway occupancy time is longer.
  SequenceCandidate fast = arrival("F", 300);
  fast.approach_tas_mps = 200.0f;
  set.runway_occupancy_s = 60.0f;
  EXPECT_FLOAT_EQ(threshold_spacing_s(set, arrival("M", 0), fast), 60.0f);
}

TEST(LandingSequence, TheOrderHoldsUntilAnEstimateIsEarlierByTheMargin) {
  SequencingSettings set;
  set.resequence_margin_s = 30;
  LandingSequencer seq(set);
  ASSERT_EQ(ids(seq.update({arrival("A", 600), arrival("B", 610)}, 0)), (std::vector<std::string>{"A", "B"}));
  // B's estimate 20 s earlier than A's: within the margin, the order stays.
  EXPECT_EQ(ids(seq.update({arrival("A", 600), arrival("B", 580)}, 10)), (std::vector<std::string>{"A", "B"}));
  // 40 s earlier: B goes first.
  EXPECT_EQ(ids(seq.update({arrival("A", 600), arrival("B", 560)}, 20)), (std::vector<std::string>{"B", "A"}));
  // ... but never past one due within the freeze time.
  LandingSequencer frozen(set);
  frozen.update({arrival("A", 200), arrival("B", 210)}, 0);
  EXPECT_EQ(ids(frozen.update({arrival("A", 200), arrival("B", 100)}, 10)), (std::vector<std::string>{"A", "B"}));
}

TEST(LandingSequence, LowFuelAndEmergencyGoFirstButNotPastACommittedAircraft) {
  SequencingSettings set;
  LandingSequencer seq(set);
  const auto slots = seq.update({arrival("A", 500), arrival("B", 520), arrival("LOW", 560, WakeCategory::Medium,
                                                                              SequencePriority::LowFuel)},
                                0);
  EXPECT_EQ(ids(slots), (std::vector<std::string>{"LOW", "A", "B"}));
  EXPECT_FLOAT_EQ(slots[0].target_s, 560);  // the low-fuel aircraft is not delayed
  EXPECT_GT(slots[1].target_s, 560);        // the others wait behind it
  // A on the final approach course before LOW goes first (it cannot wait); an emergency
  // passes the low-fuel aircraft, and nobody passes one on the final approach course.
  const auto next = seq.update({arrival("A", 490, WakeCategory::Medium, SequencePriority::None, true),
                                arrival("B", 510), arrival("LOW", 550, WakeCategory::Medium, SequencePriority::LowFuel),
                                arrival("EMG", 700, WakeCategory::Medium, SequencePriority::Emergency)},
                               10);
  EXPECT_EQ(ids(next), (std::vector<std::string>{"A", "EMG", "LOW", "B"}));
  LandingSequencer committed(set);
  committed.update({arrival("A", 500, WakeCategory::Medium, SequencePriority::None, true)}, 0);
  EXPECT_EQ(ids(committed.update({arrival("A", 490, WakeCategory::Medium, SequencePriority::None, true),
                                  arrival("EMG", 600, WakeCategory::Medium, SequencePriority::Emergency)},
                                 10)),
            (std::vector<std::string>{"A", "EMG"}));
}

TEST(LandingSequence, AircraftThatLeaveAreForgotten) {
  LandingSequencer seq(SequencingSettings{});
  seq.update({arrival("A", 300), arrival("B", 400)}, 0);
  const auto slots = seq.update({arrival("B", 390)}, 10);
  ASSERT_EQ(ids(slots), (std::vector<std::string>{"B"}));
  EXPECT_FLOAT_EQ(slots[0].target_s, 390);  // no gap behind an aircraft that landed
  EXPECT_EQ(slots[0].number, 1);
}

TEST(LandingSequence, TheDistanceForATimeInvertsTheEstimate) {
  const real gate_m = 9000, far = 128.6f, gate = 85.0f;
  for (real d : {1000.0f, 9000.0f, 20000.0f, 60000.0f}) {
    EXPECT_NEAR(approach_distance_m(approach_time_s(d, gate_m, far, gate), gate_m, far, gate), d, 0.05f) << d;
  }
  // A delay of 60 s asks for 60 s more at the far speed.
  EXPECT_NEAR(approach_distance_m(approach_time_s(30000, gate_m, far, gate) + 60, gate_m, far, gate), 30000 + 60 * far,
              0.1f);
}

}  // namespace
}  // namespace tma
