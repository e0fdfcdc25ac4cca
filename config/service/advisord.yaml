# tma-advisord on the report's TMA (the Quick start's main job, with tma-plant flying
# config/scenarios/mixed.yaml): CPU profile, the scenario's wind model for the prediction.
name: tma-advisord
airport: ../airports/report_tma.yaml
solver: ../solver/cpu.yaml
# The prediction model's wind: the same model the mixed scenario's plant flies in.
wind: {kind: correlated}  # Lymperopoulos-Lygeros field, report defaults (SPEC E9)
openap_dir: ""            # empty: the built-in A320; other types get an A320 surrogate
clock:
  mode: realtime          # realtime | lockstep (updates on the source's frames, reproducible)
  rate: 1.0               # K: run K times faster than real time (simulation); deadlines scale by 1/K
  budget_fraction: 0.6    # the optimiser stops iterating at 60 % of the interval (anytime)
  publish_fraction: 0.9   # not solved by 90 %: fallback advisories are published instead
  phase_fraction: 0.05    # first tick 5 % of an interval after the first sample
picture:
  stale_after_s: 20       # two intervals: samples further behind the service's clock are stale, silent aircraft dropped
  future_after_s: 20      # two intervals: samples further ahead of the service's clock are rejected (future)
  coast_s: 40             # a confirmed aircraft of a trusted source silent this long is still planned, flown on from its last state
  sources:                # per DDS writer (src/service/source_book.hpp)
    max_aircraft: 200     # aircraft held at once; also what it may bring when it joins
    new_ids_per_s: 0.5    # new ids per second after its join (30 a minute)
    burst_ids: 10         # new ids at once after its join
    max_sources: 256
    probation_s: 30       # a source joining after start-up is heard but not advised this long
dds:
  domain: 0
  qos_file: qos.xml
  # loopback: the Quick start runs everything on this machine (tma-plant --network loopback).
  # For sources or displays on other machines set host, and start the tools with --network host.
  network: loopback
  topics:
    states: tma/aircraft_states
    frames: tma/surveillance_frames
    advisories: tma/advisories
    status: tma/service_status
