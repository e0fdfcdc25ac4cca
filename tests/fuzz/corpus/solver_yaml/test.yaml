# Small profile for the test suite: enough to land and separate, fast on 2 cores.
name: test
backend: cpu
smc:
  particles: 256
  iterations: 16
  seed: 1
  warm_start: true
  warm_start_fraction: 0.1
  # Initial particles hold one control over the horizon (smooth plans from the start).
  hold_initial_controls: true
  # Bank perturbed by 0.5 deg per iteration: at SPEC's 2 deg the flown heading wove by 2-5
  # deg a step (arrivals turned 100-150 deg more than their reference paths), and the mixed
  # scenario's departures wandered into conflicts (10 seeds: 133-200 steps, one loss of
  # separation; at 0.5, 120-138 steps and none).
  perturbation: {throttle: 0.05, bank_deg: 0.5, climb_deg: 0.5}
mpc:
  horizon: 6
  dt_s: 10
model:
  # Flyable plans (issue 15). solver/report.yaml keeps the report's formulation.
  # - Guidance that lands: the intercept field joins the runway axis outside the landing
  #   gate (src/core/intercept_field.hpp); the report's circles meet it only at the
  #   threshold, under the 150 m floor, and arrivals looped to enter the envelope.
  #   An arrival too high for its path has the join point moved out along the extended
  #   centreline, up to 30 km (src/core/path_stretch.hpp): recorded SFO arrivals enter
  #   1-3 km above the profile and, with a fixed join point, lost it in loops there.
  flow_field: {kind: intercept, join_distance_m: 14000, turn_radius_m: 3000, capture_cone_deg: 15, stretch_max_m: 30000}
  # - A reference profile along the distance to go (costs/approach_profile.hpp): height
  #   and speed targets with a level deceleration segment before the gate sized by the
  #   type's own drag, and a progress term scoring the profile time used up (a cost-to-go).
  reference_profile: {enabled: true, angle_scale_deg: 3, decel_margin: 1.3, error_distance_max_m: 15000, descent_fraction: 0.85}
  # - No climb-descend-climb within a phase, and gentle control changes: arrivals never
  #   climb, departures never descend; the climb angle changes by at most 1 deg a step.
  #   Arrivals may use the speed brakes (a throttle below 0, src/core/aircraft_state.hpp
  #   Control): one that enters above its idle profile too close to stretch its path loses
  #   the height and the speed together, as a pilot would, instead of looping.
  envelope: {arrival_climb_max_deg: 0, departure_climb_min_deg: 0, climb_change_max_deg: 1,
             bank_change_max_deg: 10, throttle_change_max: 0.3, arrival_speed_brake_max: 1}
  weights:
    arrival: {heading: 0.25, descent: 0.25, fuel: 0.10, approach_speed: 0.15, progress: 0.15, smoothness: 0.10}
    # Departures: the report's weights with 0.15 of bearing and speed moved to the progress
    # term (costs/departure_progress.hpp: distance gained towards the exit point). On this
    # 60 s horizon, shorter than reversing a turn takes, the report's terms let departures
    # that turned past their bearing circle on (config/service/test/short_mixed.yaml, L 128:
    # 2 of 20 seeds still inside the TMA after 700 s); with it none did, and on test.yaml the
    # largest turning over the reference path fell from 238 to 56 deg (report set), 199 to
    # 46 (Gatwick). No smoothness weight: taken from bearing and speed, the head-on pair
    # turned away round the airport (the rate limits above smooth them).
    departure: {bearing: 0.3, fuel: 0.1, altitude: 0.25, speed: 0.2, progress: 0.15}
  # Departures: the fuel term net of energy (costs/departure_energy.hpp), as in cpu.yaml,
  # shadow.yaml and report_flyable.yaml. Without it they flew level (SPEC E3's fuel term
  # outbid the altitude term; SFO departures left the TMA 1-3 km up against 4-7 recorded).
  # Before the arrivals had speed brakes, the mixed scenario lost separation on 1 seed of 10
  # with it (two arrivals at ARR07's entry); with them, none on 10 seeds.
  # A speed error of 25 m/s scores 0 (SPEC E8's 50 let arrivals keep 250 kt too long and
  # meet the gate too fast).
  scales: {speed_mps: 25}
  departure_fuel: {net_of_energy: true}
  # Plans sat at exactly 3 NM and the plant's own wind closed the gap now and then (one
  # loss in 10 seeds of the mixed scenario); a 0.25 NM planning buffer removed it and saved
  # fuel. The plant and every report measure the 3 NM minimum itself.
  separation: {planning_buffer_nm: 0.25}
