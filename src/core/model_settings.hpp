#pragma once
/// @file model_settings.hpp
/// @brief Settings of the prediction model, constraints and costs (SPEC defaults table).
/// Plain data, passed by value to host and device code. Every field is a config setting.
#include "constants.hpp"

namespace tma {

/// Unary flight-envelope limits (report section "Constraint Handling").
struct EnvelopeLimits {
  real z_min_m = 150.0f;        ///< SPEC: the landing envelope lies above 150 m
  real z_max_m = 12000.0f;
  real climb_min_rad = -6.0f * kDegToRad;
  real climb_max_rad = 10.0f * kDegToRad;
  real bank_max_rad = 25.0f * kDegToRad;  ///< |phi| <= bank_max
  real tas_min_mps = 70.0f;
  real tas_max_mps = 180.0f;
  bool low_altitude_speed_limit = true;   ///< 250 kt below 10,000 ft
  real low_altitude_tas_max_mps = 128.6f;
  real low_altitude_ceiling_m = 3048.0f;
  /// Climb-angle limits by phase of flight (issue 15: no climb-descend-climb within a
  /// phase): an arrival never climbs above `arrival_climb_max_rad` and a departure never
  /// descends below `departure_climb_min_rad`. The defaults are the shared limits (the
  /// report's formulation); the flyable profiles set both to 0 (level flight allowed).
  real arrival_climb_max_rad = 10.0f * kDegToRad;
  real departure_climb_min_rad = -6.0f * kDegToRad;
  /// Lowest throttle of a plan: 0 (idle, SPEC C6), or below 0 where the speed brakes may be
  /// used (Control). Set per phase of flight by phase_envelope, from the setting below.
  real throttle_min = 0.0f;
  /// How far an arrival's plan may put the speed brakes out (0 to 1; 0: never, the report's
  /// formulation). An arrival that enters above its idle descent profile and too close to
  /// stretch its path, as San Francisco's arrivals over the bay do, can only lose the height
  /// and the speed together with them (issue 16: without them it looped near the runway).
  real arrival_speed_brake_max = 0.0f;
  /// Largest change of each control from one step to the next, and from the control flown
  /// now to a plan's first step (smc_kernels.hpp limit_control_change; 0: unlimited, the
  /// report's formulation). A plan a pilot can fly changes its climb angle gently: with
  /// these the flown climb command never jumps, however the particles were drawn.
  real climb_change_max_rad = 0.0f;
  real bank_change_max_rad = 0.0f;
  real throttle_change_max = 0.0f;
};

/// Cylinder separation minima, centre to centre (SPEC C7, report eq. avoidance).
struct SeparationMinima {
  real horizontal_m = 5556.0f;  ///< 3 NM = 2 P_r
  real vertical_m = 304.8f;     ///< 1,000 ft = 2 P_h
  /// Added to the horizontal minimum in the optimiser's predictions only (the plant and
  /// every report use the minimum itself). The predictions sample only SampleSchedule(J)
  /// winds, so plans sit right at the minimum and the true wind's tail can close it; a
  /// buffer, as controllers keep one, covers that. 0 is the report's formulation.
  real planning_buffer_m = 0.0f;
  /// Skip the checks of pairs that cannot come within the minima inside the horizon
  /// (separation_culling.hpp): exact, the same plans and weights as checking every pair,
  /// in less time where most pairs are far apart. Off only to compare.
  bool cull_distant_pairs = true;
};

/// Landing envelope in the arrival runway's frame (SPEC E6, report eqs TO_init).
struct LandingEnvelope {
  real radius_m = 10000.0f;            ///< P_runway
  real cone_rad = 10.0f * kDegToRad;   ///< P_chi, used for the cone and the heading
  real glide_rad = 3.0f * kDegToRad;   ///< beta_f
  real glide_tol_rad = 1.0f * kDegToRad; ///< P_beta
  real tas_max_mps = 90.0f;            ///< P_vs
};

/// When an arrival flies in the approach configuration (SPEC defaults table).
struct ApproachConfigSettings {
  real distance_m = 20000.0f;    ///< within this distance of the threshold
  real tas_below_mps = 100.0f;   ///< and slower than this
  real gear_below_m = 600.0f;    ///< gear down below this height
};

/// Departure cost weights alpha_1..4 (report table "coeff"): bearing, fuel, altitude, speed.
struct DepartureWeights {
  real bearing = 0.4f;
  real fuel = 0.1f;
  real altitude = 0.25f;
  real speed = 0.25f;
  real progress = 0.0f;    ///< towards the exit point (costs/departure_progress.hpp); 0: the report's cost
  real smoothness = 0.0f;  ///< control changes between steps (costs/smoothness.hpp); 0: the report's cost
};

/// Arrival cost weights (SPEC E7): flow-field heading, descent angle, fuel, and the
/// approach-speed extension (costs/approach_speed.hpp; 0 keeps the report's cost).
struct ArrivalWeights {
  real heading = 0.25f;
  real descent = 0.65f;
  real fuel = 0.10f;
  real speed = 0.0f;
  real progress = 0.0f;    ///< cost-to-go (costs/approach_profile.hpp); 0: the report's cost
  real smoothness = 0.0f;  ///< control changes between steps (costs/smoothness.hpp)
};

/// Nominal approach-speed profile of the approach-speed term.
struct ApproachSpeedProfile {
  real entry_tas_mps = 128.6f;  ///< far from the runway: 250 kt
  real gate_tas_mps = 85.0f;    ///< at the landing envelope's radius, under P_vs
  real ramp_m = 20000.0f;       ///< arc distance over which the speed falls
};

/// The reference approach profile (costs/approach_profile.hpp): when on, the descent term
/// scores height against the profile's height at the distance to go instead of the glide
/// angle from anywhere, and the approach-speed term follows the profile's speed.
struct ReferenceProfileSettings {
  bool enabled = false;
  real angle_scale_rad = 3.0f * kDegToRad;  ///< glide-angle error at which the descent term reaches 0
  /// The level segment is this many times the distance idle drag needs: slack for a plan
  /// that starts to slow a little late (at 1 the profile leaves none, and a late start
  /// meets the gate too fast).
  real decel_margin = 1.3f;
  /// An arrival more than this below its profile may climb (EnvelopeLimits'
  /// arrival_climb_max_rad is lifted for it): the way back after a missed approach.
  real recovery_below_m = 200.0f;
  /// The descent term sees the height error as an angle from at most this far out (0: from
  /// the threshold, however far). Beyond the level segment the profile descends at the idle
  /// angle, the steepest an arrival holds without speeding up, so height above it cannot be
  /// lost later: seen from 60 km, 300 m is 0.3 deg and scored next to nothing, and arrivals
  /// from behind the runway reached their final turn 400 m high and looped (measured).
  real error_distance_max_m = 0.0f;
  /// Beyond the level segment the profile descends at this share of the type's idle
  /// descent angle. At 1 it is the steepest descent an arrival holds at its entry speed,
  /// which is the 250 kt limit: a plan that falls behind it (a shallower step, a gust)
  /// can never catch up, and arrivals reached the final turn 300-450 m high and fast
  /// (measured); below 1 an idle descent steeper than the profile wins height back.
  real descent_fraction = 1.0f;
};

/// The departure fuel term (J^D_2).
struct DepartureFuelSettings {
  /// false: SPEC E3, the fuel burnt over the horizon. true: the fuel burnt less what the
  /// energy gained towards the targets (height to the target altitude, speed to the target
  /// speed) is worth at full thrust (costs/departure_energy.hpp). With SPEC E3 a climb at full
  /// thrust scored about 0.7 of the fuel weight below level flight at part thrust, more than
  /// the altitude term gave for the height, so departures flew level: the report's 12
  /// single departures left its 30 km TMA at 870-1,490 m (23-52 % of the height their
  /// full-thrust references gained), re-flown SFO ones 3-5 km lower than recorded. Fuel turned into height is not lost: it is fuel the climb would burn
  /// later (a cost-to-go).
  bool net_of_energy = false;
};

/// Control changes between consecutive steps at which the smoothness term reaches 0.
struct SmoothnessScales {
  real throttle = 0.2f;
  real bank_rad = 10.0f * kDegToRad;
  real climb_rad = 1.0f * kDegToRad;
};

/// Scales of the terms that have no natural bound (SPEC E8).
struct CostScales {
  real speed_mps = 50.0f;
  real descent_rad = 10.0f * kDegToRad;
  /// Heading error at which the arrival heading term reaches 0 (the report: pi, SPEC E8).
  real heading_rad = kPi;
};

/// Which arrival guidance the heading term follows (flow_field.hpp).
enum class FlowKind : int {
  Circles = 0,    ///< the report's field: SPEC E4 circles through the threshold, bounded in radius
  Intercept = 1,  ///< joins the runway axis outside the gate (intercept_field.hpp)
};

/// Arrival guidance: SPEC E4 circles bounded in radius, or the intercept field.
struct FlowFieldSettings {
  FlowKind kind = FlowKind::Circles;
  real max_radius_m = 15000.0f;  ///< Circles: R_max; 0 = unbounded (pure SPEC E4)
  /// Intercept: field lines within `capture_cone_rad` of the axis (seen from the threshold)
  /// turn onto it with an offset `capture_gain` times their angle, at most
  /// `capture_max_rad` (a localiser capture); from elsewhere they fly the shortest
  /// tangent-and-turn path (radius `turn_radius_m`) to the join point on the axis,
  /// `join_distance_m` from the threshold, which is outside the landing gate.
  real capture_cone_rad = 12.0f * kDegToRad;
  real capture_gain = 3.0f;
  real capture_max_rad = 30.0f * kDegToRad;
  real join_distance_m = 18000.0f;
  real turn_radius_m = 4000.0f;
  /// Path stretching (path_stretch.hpp; Intercept only): an arrival higher than its profile
  /// allows for the guidance's distance to go has its join point moved out along the
  /// extended centreline, by whole `stretch_step_m`, at most `stretch_max_m` (0: off), until
  /// the path is long enough to lose the height at its profile's descent angle; a controller
  /// extends the downwind leg the same way. Height within `stretch_tolerance_m` of the
  /// profile is left to the descent (the level segment takes up the rest).
  real stretch_max_m = 0.0f;
  real stretch_step_m = 1000.0f;
  real stretch_tolerance_m = 200.0f;
  /// Beyond the nominal join point, out to the moved one, the final approach course: field
  /// lines within this of the axis capture onto it, as the cone does inside.
  real corridor_halfwidth_m = 1000.0f;
  /// Per aircraft and update, not configured: how far prepare_tasks moved this arrival's
  /// join point out (AircraftTask::join_extension_m; 0 for a copy of the settings).
  real extension_m = 0.0f;
};

/// Everything the rollout needs besides the aircraft themselves.
struct ModelSettings {
  real dt_s = 10.0f;  ///< MPC step
  int horizon = 6;    ///< H
  real tma_radius_m = 30000.0f;  ///< D_TMA: departures leave the problem beyond it
  EnvelopeLimits envelope;
  SeparationMinima separation;
  LandingEnvelope landing;
  FlowFieldSettings flow;
  ApproachConfigSettings approach;
  DepartureWeights departure_weights;
  ArrivalWeights arrival_weights;
  ApproachSpeedProfile approach_speed;
  ReferenceProfileSettings profile;
  DepartureFuelSettings departure_fuel;
  SmoothnessScales smoothness;
  CostScales scales;
};

/// Largest horizon a rollout supports (stack arrays); checked at start-up.
constexpr int kMaxHorizon = 32;
/// Largest number of aircraft in one problem; checked at start-up.
constexpr int kMaxAircraft = 64;

} // namespace tma
