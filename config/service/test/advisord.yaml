# tma-advisord for the DDS integration tests (tests/service): the small test profile on the
# report's TMA, 20 times faster than real time (a 0.5 s update interval). Each test passes
# its own --domain (and, where it tests them, other overrides).
name: tma-advisord
airport: ../../airports/report_tma.yaml
solver: solver.yaml
wind: {kind: iid, iid_sigma_mps: 2.0}
clock:
  mode: realtime
  rate: 20
  budget_fraction: 0.5
  publish_fraction: 0.85
  phase_fraction: 0.1
dds:
  domain: 0
  qos_file: ../qos.xml
  # Every test runs on this machine: tma-plant --network loopback, the tests' own participants
  # tma_participant_loopback (tests/service/harness.hpp); InteropCyclone also runs it with host.
  network: loopback
