# Small profile for the DDS integration tests: the test profile's model (config/solver/
# test.yaml) with fewer particles and iterations, so a loop over DDS runs in seconds on 2
# shared cores.
name: service-test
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
