# The report's configuration: L = 10,240 particles, J_max = 100,
# SampleSchedule(J) = floor(3 + 5 e^(0.05 J)), H = 6, dt = 10 s (report "Simulation Setup").
# Far too slow for a 2-core CPU in closed loop; meant for the GPU backend.
name: report
backend: auto
smc:
  particles: 10240
  iterations: 100
  seed: 1
  schedule: {base: 3, scale: 5, rate: 0.05}
  perturbation: {throttle: 0.05, bank_deg: 2, climb_deg: 0.5}
  warm_start: true
  warm_start_fraction: 0.1
mpc:
  horizon: 6
  dt_s: 10
