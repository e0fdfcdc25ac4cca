# tma-advisord in shadow mode at San Francisco: advises the recorded traffic that tma-replay
# publishes (README "tma-replay"). The airport file is the frame tma-replay publishes in with
# --airport KSFO --arrival-runway 28L --departure-runway 1R --radius-km 50; the interval is the
# profile's mpc.dt_s (10 s), tma-replay's default --interval. Run both with the same --rate.
name: tma-advisord
airport: ../airports/ksfo.yaml
solver: ../solver/shadow.yaml
wind: {kind: iid, iid_sigma_mps: 2.0}
openap_dir: ""            # empty: the built-in A320; other types are advised on its surrogate
clock:
  mode: realtime
  rate: 1.0               # the replay's --rate
  budget_fraction: 0.6
  publish_fraction: 0.9
  phase_fraction: 0.05    # just after each frame of the replay
picture:
  stale_after_s: 20       # two intervals; at --sampling recorded raise it above the sampling (e.g. 150)
dds:
  domain: 0
  qos_file: qos.xml
  # host (the default, tma-replay's too): the feed may come from another machine. All on one
  # machine also works with loopback here and tma-replay --network loopback.
  network: host
