# The report's configuport
backbackend: auto
smc:
  particles: 10240
  iterations: 100
  seed: 1
  schedule: {base: 3, scale: 5, rate: 0.25}
  perturbation: {throttle: 0.05, bank_deg: 2, climb_deg: 0.5}
  warm_start: true
  warm_start_fraction: 0.1
mpc:
  horizon: 6
  dt_s: 10
