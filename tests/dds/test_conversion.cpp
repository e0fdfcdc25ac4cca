// IDL <-> core converters: model quantities come back bit for bit (a DDS loop must feed the
// controller exactly what tma-sim does), bounds are checked before a write, and bad values
// pass through unchanged for the traffic picture to reject. No DDS participant involved.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "adapters/dds/advisory_conversion.hpp"
#include "adapters/dds/clean_key_type.hpp"
#include "adapters/dds/frame_conversion.hpp"
#include "adapters/dds/heading_conversion.hpp"
#include "adapters/dds/key_payload.hpp"
#include "adapters/dds/state_conversion.hpp"
#include "adapters/dds/status_conversion.hpp"
#include "core/angles.hpp"
#include "tma_idl/aircraft_statePubSubTypes.h"

namespace tma::dds {
namespace {

bool same_bits(const AircraftState& a, const AircraftState& b) { return std::memcmp(&a, &b, sizeof(AircraftState)) == 0; }
bool same_bits(real a, real b) { return std::memcmp(&a, &b, sizeof(real)) == 0; }

StateMessage sample_state() {
  StateMessage m;
  m.id = "4CA123";
  m.callsign = "EZY12AB";
  m.icao_type = "A20N";
  m.role = Role::Departure;
  m.time_s = 1234.5;
  m.lat_deg = 51.15;
  m.lon_deg = -0.19;
  m.altitude_msl_m = 1200.0;
  m.state = AircraftState{-1234.567f, 9876.54f, 1111.1f, 123.4f, 2.5f, 61234.5f};
  m.vertical_rate_mps = 7.5;
  m.intent.desired_bearing_rad = compass_deg_to_chi(300.0);
  m.intent.target_alt_m = 9000.0f;
  m.intent.target_tas_mps = 130.0f;
  m.source = StateSource::Live;
  m.emergency = true;
  return m;
}

/// Difference of two compass headings, wrapped to [-180, 180).
double compass_diff(double a, double b) { return std::remainder(a - b, 360.0); }

TEST(DdsHeading, CompassConventionOfSpecC2) {
  EXPECT_NEAR(compass_diff(chi_to_compass_deg(0.0f), 90.0), 0.0, 1e-9);           // east
  EXPECT_NEAR(compass_diff(chi_to_compass_deg(kPi / 2.0f), 0.0), 0.0, 1e-5);      // north
  EXPECT_NEAR(compass_diff(chi_to_compass_deg(-kPi / 2.0f), 180.0), 0.0, 1e-5);   // south
  EXPECT_NEAR(std::fabs(compass_deg_to_chi(270.0)), kPi, 1e-6);                   // west: either end
  EXPECT_NEAR(compass_deg_to_chi(45.0), kPi / 4.0f, 1e-7);
  EXPECT_NEAR(compass_deg_to_chi(405.0), kPi / 4.0f, 1e-6);    // any finite input
  EXPECT_TRUE(std::isnan(compass_deg_to_chi(std::numeric_limits<double>::quiet_NaN())));
}

TEST(DdsHeading, ConfigHeadingsSurviveTheRoundTripBitForBit) {
  // Bearings and headings from config files (compass_deg_to_chi of whole and decimal
  // degrees), the ends of [-kPi, kPi), and a seeded sweep of floats down to 1e-8 rad from
  // zero (below that the 90-degree offset of the compass in double drops bits; the model
  // state therefore travels as chi itself).
  std::vector<real> chis{-kPi, std::nextafter(-kPi, 0.0f), 0.0f, -0.0f, std::nextafter(kPi, 0.0f),
                         kPi / 2.0f, -kPi / 2.0f, 1e-7f, -1e-7f, 1e-8f};
  for (int deg = 0; deg < 3600; ++deg) chis.push_back(tma::compass_deg_to_chi(static_cast<real>(deg) * 0.1f));
  std::mt19937 rng(7);
  std::uniform_real_distribution<real> u(-kPi, kPi);
  for (int i = 0; i < 200000; ++i) chis.push_back(wrap_pi(u(rng)));
  for (real chi : chis) {
    const double psi = chi_to_compass_deg(chi);
    ASSERT_GE(psi, 0.0) << chi;
    ASSERT_LT(psi, 360.0) << chi;
    const real back = compass_deg_to_chi(psi);
    // -0 and +0 are the same heading; everything else must be the same float.
    ASSERT_TRUE(same_bits(back, chi) || (chi == 0.0f && back == 0.0f)) << chi << " -> " << psi << " -> " << back;
  }
}

TEST(DdsStateConversion, ModelHeadingTravelsExactlyWhateverItsValue) {
  for (real chi : {kPi, -kPi, 1e-30f, -1e-30f, 0.0f, 2.5f, std::nextafter(kPi, 0.0f)}) {
    StateMessage m = sample_state();
    m.state.chi_rad = chi;
    const StateMessage b = from_idl(to_idl(m));
    EXPECT_TRUE(same_bits(b.state.chi_rad, chi)) << chi << " -> " << b.state.chi_rad;
  }
}

TEST(DdsStateConversion, WithoutALocalHeadingTheCompassHeadingIsUsed) {
  tma_idl::AircraftState s = to_idl(sample_state());
  s.local_state().chi_rad(kNaN);
  s.heading_deg(180.0);
  EXPECT_NEAR(from_idl(s).state.chi_rad, -kPi / 2.0f, 1e-6);
}

TEST(DdsStateConversion, RoundTripIsExact) {
  const StateMessage m = sample_state();
  ASSERT_EQ(check_bounds(m), "");
  const tma_idl::AircraftState s = to_idl(m);
  EXPECT_NEAR(s.heading_deg(), 90.0 - 2.5 * 180.0 / 3.14159265358979 + 360.0, 1e-5);
  const StateMessage b = from_idl(s);
  EXPECT_EQ(b.id, m.id);
  EXPECT_EQ(b.callsign, m.callsign);
  EXPECT_EQ(b.icao_type, m.icao_type);
  EXPECT_EQ(b.role, Role::Departure);
  EXPECT_EQ(b.role_code, 1);
  EXPECT_EQ(b.time_s, m.time_s);
  EXPECT_EQ(b.lat_deg, m.lat_deg);
  EXPECT_EQ(b.lon_deg, m.lon_deg);
  EXPECT_EQ(b.altitude_msl_m, m.altitude_msl_m);
  EXPECT_TRUE(same_bits(b.state, m.state));
  EXPECT_EQ(b.vertical_rate_mps, m.vertical_rate_mps);
  EXPECT_TRUE(same_bits(b.intent.desired_bearing_rad, m.intent.desired_bearing_rad));
  EXPECT_EQ(b.intent.target_alt_m, m.intent.target_alt_m);
  EXPECT_EQ(b.intent.target_tas_mps, m.intent.target_tas_mps);
  EXPECT_EQ(b.source, StateSource::Live);
  EXPECT_TRUE(b.emergency);
}

TEST(DdsStateConversion, BadValuesPassThroughForThePictureToReject) {
  StateMessage m = sample_state();
  m.state.x_m = std::numeric_limits<real>::quiet_NaN();
  m.state.mass_kg = -5.0f;
  m.intent.desired_bearing_rad = std::numeric_limits<real>::quiet_NaN();
  tma_idl::AircraftState s = to_idl(m);
  s.tas_mps(1e300);                                   // beyond float: must become inf, not UB
  s.role(static_cast<tma_idl::Role>(7));              // an enumerator this build does not know
  const StateMessage b = from_idl(s);
  EXPECT_TRUE(std::isnan(b.state.x_m));
  EXPECT_EQ(b.state.mass_kg, -5.0f);
  EXPECT_TRUE(std::isinf(b.state.tas_mps));
  EXPECT_TRUE(std::isnan(b.intent.desired_bearing_rad));
  EXPECT_EQ(b.role_code, 7);
}

TEST(DdsStateConversion, StringsBeyondTheIdlBoundsAreReportedNotTruncated) {
  StateMessage m = sample_state();
  m.id = std::string(12, 'X');
  m.callsign = "TOOLONGCS";
  const std::string why = check_bounds(m);
  EXPECT_NE(why.find("id 'XXXXXXXXXXXX' has 12 characters, at most 11"), std::string::npos) << why;
  EXPECT_NE(why.find("callsign"), std::string::npos) << why;
  m.id = std::string(11, 'X');
  m.callsign = "BAW123";
  EXPECT_EQ(check_bounds(m), "");
}

AdvisoryMessage sample_advisory(int steps) {
  AdvisoryMessage a;
  a.id = "ARR01";
  a.callsign = "ARR01";
  a.update = 42;
  a.valid_from_s = 420.0;
  a.step_s = 10.0;
  a.plan_source = PlanSource::Shifted;
  a.terms = ControllerTerms{271.5, 5000.0, 250.0, -1200.0};
  for (int k = 0; k < steps; ++k) {
    PlanStepMessage p;
    p.time_s = 430.0 + 10.0 * k;
    p.control = Control{0.123456f + 0.01f * static_cast<real>(k), -0.3f, -0.05f};
    p.thrust_n = 20000.0 + k;
    p.state = AircraftState{1000.0f * static_cast<real>(k), -5.5f, 1500.0f, 120.0f, -2.9f, 60000.0f};
    a.trajectory.push_back(p);
  }
  a.costs.total = 0.7f;
  a.costs.heading = 0.9f;
  a.costs.descent = 0.6f;
  a.costs.fuel = 0.95f;
  a.flags.fallback = true;
  a.flags.predicted_conflict = true;
  a.flags.surrogate_type = true;
  a.flags.coasted = true;
  a.iterations = 16;
  a.performance_type = "A320";
  a.landing.number = 3;
  a.landing.runway = "28R";
  a.landing.threshold_time_s = 1234.5;
  a.landing.delay_s = 96.25;
  a.landing.wake_category = 'H';
  a.landing.priority = SequencePriority::LowFuel;
  return a;
}

TEST(DdsAdvisoryConversion, RoundTripIsExactAndNextIsTheFirstStep) {
  const AdvisoryMessage a = sample_advisory(6);
  ASSERT_EQ(check_bounds(a), "");
  const tma_idl::Advisory s = to_idl(a);
  EXPECT_EQ(s.next().throttle(), static_cast<double>(a.trajectory[0].control.throttle));
  EXPECT_EQ(s.next().thrust_n(), a.trajectory[0].thrust_n);
  const AdvisoryMessage b = from_idl(s);
  EXPECT_EQ(b.id, a.id);
  EXPECT_EQ(b.update, 42u);
  EXPECT_EQ(b.plan_source, PlanSource::Shifted);
  EXPECT_EQ(b.terms.heading_deg, 271.5);
  EXPECT_EQ(b.terms.vertical_rate_fpm, -1200.0);
  ASSERT_EQ(b.trajectory.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(0, std::memcmp(&b.trajectory[k].control, &a.trajectory[k].control, sizeof(Control))) << k;
    EXPECT_TRUE(same_bits(b.trajectory[k].state, a.trajectory[k].state)) << k;
    EXPECT_EQ(b.trajectory[k].time_s, a.trajectory[k].time_s);
  }
  EXPECT_EQ(b.costs.total, 0.7f);
  EXPECT_EQ(b.costs.descent, 0.6f);
  EXPECT_TRUE(b.flags.fallback);
  EXPECT_TRUE(b.flags.predicted_conflict);
  EXPECT_TRUE(b.flags.surrogate_type);
  EXPECT_TRUE(b.flags.coasted);
  EXPECT_FALSE(b.flags.no_feasible_plan);
  EXPECT_EQ(b.iterations, 16);
  EXPECT_EQ(b.performance_type, "A320");
  EXPECT_EQ(b.landing.number, 3);
  EXPECT_EQ(b.landing.runway, "28R");
  EXPECT_EQ(b.landing.threshold_time_s, 1234.5);
  EXPECT_EQ(b.landing.delay_s, 96.25);
  EXPECT_EQ(b.landing.wake_category, 'H');
  EXPECT_EQ(b.landing.priority, SequencePriority::LowFuel);
}

// A runway designator beyond the IDL's 8 characters cannot be written: named, not cut.
TEST(DdsAdvisoryConversion, ALandingRunwayNameBeyondItsBoundIsNamed) {
  AdvisoryMessage a = sample_advisory(2);
  a.landing.runway = "RUNWAY28RX";
  EXPECT_NE(check_bounds(a).find("landing.runway"), std::string::npos) << check_bounds(a);
}

// A throttle below 0 is the speed brakes at idle (core Control): on the wire the throttle
// stays in its [0, 1] and the brakes have their own field; the round trip restores the one
// number exactly.
TEST(DdsAdvisoryConversion, SpeedBrakesTravelInTheirOwnField) {
  AdvisoryMessage a = sample_advisory(3);
  a.trajectory[1].control.throttle = -0.375f;
  a.trajectory[2].control.throttle = -1.0f;
  const tma_idl::Advisory s = to_idl(a);
  EXPECT_EQ(s.next().speed_brake(), 0.0);
  EXPECT_EQ(s.trajectory()[1].control().throttle(), 0.0);
  EXPECT_EQ(s.trajectory()[1].control().speed_brake(), 0.375);
  EXPECT_EQ(s.trajectory()[2].control().speed_brake(), 1.0);
  const AdvisoryMessage b = from_idl(s);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(b.trajectory[k].control.throttle, a.trajectory[k].control.throttle) << k;
  }
}

TEST(DdsAdvisoryConversion, TrajectoryBeyondThirtyTwoStepsIsReported) {
  EXPECT_EQ(check_bounds(sample_advisory(32)), "");
  const std::string why = check_bounds(sample_advisory(33));
  EXPECT_NE(why.find("trajectory has 33 elements, at most 32"), std::string::npos) << why;
}

TEST(DdsStatusConversion, RoundTrip) {
  StatusMessage m;
  m.service = "tma-advisord";
  m.update = 7;
  m.picture_time_s = 70.0;
  m.solve_ms = 123.25;
  m.budget_ms = 300.0;
  m.iterations = 12;
  m.deadline_met = false;
  m.stopped_early = true;
  m.backend = "cpu";
  m.active_aircraft = 5;
  m.advisories = 5;
  m.fallback_advisories = 5;
  m.infeasible_aircraft = 1;
  m.predicted_conflicts = 2;
  m.surrogate_aircraft = 1;
  m.missed_ticks = 3;
  m.rejected = RejectionCounts{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  m.solved_advisories = 0;
  m.held_over_capacity = 4;
  m.unadvised_aircraft = 200;
  m.coasting_aircraft = 3;
  m.dds_rejected_samples = 11;
  m.dds_lost_samples = 12;
  m.incompatible_state_writers = 13;
  m.lenient_state_writers = 14;
  m.update_interval_s = 10.0;
  m.clock_rate = 20.0;
  m.sources = 2;
  m.sources_over_limit = 1;
  m.source_status.push_back(SourceStatusMessage{std::string(32, 'a'), 200, 300, 10000, 9800, 0, true, false});
  m.source_status.push_back(SourceStatusMessage{"plant", 4, 80, 0, 0, 0, false, true});
  ASSERT_EQ(check_bounds(m), "");
  const StatusMessage b = from_idl(to_idl(m));
  EXPECT_EQ(b.service, m.service);
  EXPECT_EQ(b.update, 7u);
  EXPECT_EQ(b.solve_ms, 123.25);
  EXPECT_FALSE(b.deadline_met);
  EXPECT_TRUE(b.stopped_early);
  EXPECT_EQ(b.backend, "cpu");
  EXPECT_EQ(b.fallback_advisories, 5);
  EXPECT_EQ(b.predicted_conflicts, 2);
  EXPECT_EQ(b.missed_ticks, 3u);
  EXPECT_EQ(b.rejected.not_finite, 1u);
  EXPECT_EQ(b.rejected.callsign_changed, 5u);
  EXPECT_EQ(b.rejected.malformed, 6u);
  EXPECT_EQ(b.rejected.future, 7u);
  EXPECT_EQ(b.rejected.source_limit, 8u);
  EXPECT_EQ(b.rejected.other_source, 9u);
  EXPECT_EQ(b.rejected.implausible, 10u);
  EXPECT_EQ(b.held_over_capacity, 4);
  EXPECT_EQ(b.unadvised_aircraft, 200);
  EXPECT_EQ(b.coasting_aircraft, 3);
  EXPECT_EQ(b.dds_rejected_samples, 11u);
  EXPECT_EQ(b.dds_lost_samples, 12u);
  EXPECT_EQ(b.incompatible_state_writers, 13u);
  EXPECT_EQ(b.lenient_state_writers, 14u);
  EXPECT_EQ(b.update_interval_s, 10.0);
  EXPECT_EQ(b.clock_rate, 20.0);
  EXPECT_EQ(b.sources, 2);
  EXPECT_EQ(b.sources_over_limit, 1);
  ASSERT_EQ(b.source_status.size(), 2u);
  EXPECT_EQ(b.source_status[0].source, std::string(32, 'a'));
  EXPECT_EQ(b.source_status[0].over_limit_rejected, 9800u);
  EXPECT_TRUE(b.source_status[0].over_limit);
  EXPECT_TRUE(b.source_status[1].on_probation);
  m.source_status.resize(17);
  EXPECT_NE(check_bounds(m), "");  // the IDL holds 16
}

// An infinite exit bearing stays infinite (it used to become NaN, "not known", before the
// picture's check for it could see it); a NaN one is "not known".
TEST(DdsStateConversion, AnInfiniteExitBearingStaysInfiniteForThePictureToReject) {
  tma_idl::AircraftState s = to_idl(sample_state());
  s.intent().exit_bearing_deg(std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isinf(from_idl(s).intent.desired_bearing_rad));
  s.intent().exit_bearing_deg(std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(std::isnan(from_idl(s).intent.desired_bearing_rad));
}

TEST(DdsAdvisoryConversion, UnitValuesAreClampedIntoTheirIdlRange) {
  AdvisoryMessage m;
  m.id = "DEP1";
  m.costs.altitude = -0.02f;  // a departure above its target altitude
  m.costs.total = 1.5f;
  m.costs.fuel = std::numeric_limits<real>::quiet_NaN();
  const tma_idl::Advisory a = to_idl(m);
  EXPECT_EQ(a.costs().altitude(), 0.0);
  EXPECT_EQ(a.costs().total(), 1.0);
  EXPECT_EQ(a.costs().fuel(), 0.0);
}

TEST(DdsFrameConversion, RoundTripKeepsTheOrder) {
  FrameMessage f{"tma-plant", 0x8000000000000001ull, 12, 120.0, {"WEST", "EAST", "ARR01"}};
  ASSERT_EQ(check_bounds(f), "");
  const FrameMessage b = from_idl(to_idl(f));
  EXPECT_EQ(b.source, "tma-plant");
  EXPECT_EQ(b.run, 0x8000000000000001ull);
  EXPECT_EQ(b.frame, 12u);
  EXPECT_EQ(b.time_s, 120.0);
  EXPECT_EQ(b.ids, f.ids);
  f.ids.assign(65, "X");
  EXPECT_NE(check_bounds(f).find("ids has 65 elements, at most 64"), std::string::npos);
}


// Fast DDS 2.9 puts another vendor's key-only dispose payload in the instance handle
// (key_payload.hpp): the id is read back from it, and nothing else is taken for one.
TEST(DdsKeyPayload, ReadsTheIdBackFromAKeyOnlyPayloadOfEitherEndianness) {
  // As Cyclone DDS 0.10 sent the dispose of "CYC2": CDR_LE, 3 bytes of padding, length 5.
  const std::uint8_t cyclone[16] = {0x00, 0x01, 0x00, 0x03, 0x05, 0, 0, 0, 'C', 'Y', 'C', '2', 0, 0, 0, 0};
  EXPECT_EQ(id_from_key_payload(cyclone), "CYC2");
  const std::uint8_t big_endian[16] = {0x00, 0x00, 0x00, 0x00, 0, 0, 0, 8, 'A', 'B', 'C', 'D', 'E', 'F', 'G', 0};
  EXPECT_EQ(id_from_key_payload(big_endian), "ABCDEFG");
}

TEST(DdsKeyPayload, AKeyHashOrGarbageGivesNoId) {
  // Fast DDS's own key hash of "CYC2" (big-endian length, no encapsulation header).
  const std::uint8_t key_hash[16] = {0, 0, 0, 5, 'C', 'Y', 'C', '2', 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(id_from_key_payload(key_hash), "");
  const std::uint8_t too_long[16] = {0x00, 0x01, 0x00, 0x00, 9, 0, 0, 0, 'A', 'B', 'C', 'D', 'E', 'F', 'G', 'H'};
  EXPECT_EQ(id_from_key_payload(too_long), "");
  const std::uint8_t unterminated[16] = {0x00, 0x01, 0x00, 0x00, 3, 0, 0, 0, 'A', 'B', 'C', 0, 0, 0, 0, 0};
  EXPECT_EQ(id_from_key_payload(unterminated), "");
  const std::uint8_t mutable_encoding[16] = {0x00, 0x03, 0x00, 0x00, 3, 0, 0, 0, 'A', 'B', 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(id_from_key_payload(mutable_encoding), "");
}

// An id's key hash does not depend on the ids hashed before it (clean_key_type.hpp): a
// short id after a long one hashes to its own CDR form, as in a fresh type support.
TEST(DdsCleanKey, AShortIdAfterALongOneHashesAsOnItsOwn) {
  using Type = CleanKeyType<tma_idl::AircraftStatePubSubType>;
  tma_idl::AircraftState longer, shorter;
  longer.id("CYCLONE03");
  shorter.id("ARR1");
  Type used;
  eprosima::fastrtps::rtps::InstanceHandle_t after_long, alone;
  ASSERT_TRUE(used.getKey(&longer, &after_long));
  ASSERT_TRUE(used.getKey(&shorter, &after_long));
  Type fresh;
  ASSERT_TRUE(fresh.getKey(&shorter, &alone));
  EXPECT_EQ(after_long, alone);
  // Big-endian length counting the NUL, the characters, the NUL, zeros.
  const std::uint8_t cdr[16] = {0, 0, 0, 5, 'A', 'R', 'R', '1', 0, 0, 0, 0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < 16; ++i) EXPECT_EQ(after_long.value[i], cdr[i]) << "byte " << i;
}

}  // namespace
}  // namespace tma::dds
