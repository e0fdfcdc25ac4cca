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
  # The plan: last_iteration (the report's "Final Sample Selection") or best_of_iterations
  # (the best particle of every iteration with at least incumbent_min_samples samples behind
  # its weights, per sample, against the last one in final_selection_samples fresh winds;
  # stop_after_stalled_iterations > 0 ends the run once it has not improved for that many).
  # At J_max = 100 the report's selection chose plans of the bench scenario that failed in
  # every wind they were scored in afterwards (README, "Plan quality against time").
  final_selection: last_iteration
  incumbent_min_samples: 32
  final_selection_samples: 128
  stop_after_stalled_iterations: 0
mpc:
  horizon: 6
  dt_s: 10
model:
  # Pairs that no sample can bring within the minima inside the horizon are not checked
  # (core/separation_culling.hpp): exact, the same plans bit for bit; false only to compare.
  separation: {cull_distant_pairs: true}
