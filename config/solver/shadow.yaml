# Shadow mode on 2 CPU cores (tma-replay feeding tma-advisord a recorded day, K times faster
# than real time): the test profile's model with few particles and iterations, so that an
# update of a busy hour at SFO (up to 14 aircraft) fits its time budget. The anytime
# optimiser stops at the budget anyway; this keeps it from stopping after one iteration.
name: shadow
backend: cpu
smc:
  particles: 128
  iterations: 10
  seed: 1
  warm_start: true
  warm_start_fraction: 0.1
mpc:
  horizon: 6
  dt_s: 10
model:
  weights:
    arrival: {heading: 0.25, descent: 0.45, fuel: 0.10, approach_speed: 0.20}
  separation: {planning_buffer_nm: 0.25}
