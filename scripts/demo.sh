#!/usr/bin/env bash
# The Quick start's main job: tma-advisord and tma-plant on config/scenarios/mixed.yaml, over
# DDS on loopback, CPU backend, with the clock accelerated RATE times (default 10: each 10 s
# update interval takes 1 s, of which the optimiser may use 0.6 s). tma-plant prints one line
# per update (active aircraft, the service's solve time, deadline met, predicted conflicts)
# and the final summary (landed, exited, fuel, minimum separation); tma-advisord's own
# per-update lines and log go to $OUT_DIR/advisord.log.
#
# The solver profile is config/solver/test.yaml (L=256, J_max=16): on 2 shared cores the run
# took 3.5 minutes (207 updates), every deadline met, all 20 aircraft landed or gone, no
# separation loss. config/solver/cpu.yaml (L=512, J_max=30) costs about four times as much
# per update; at RATE=10 its 0.6 s budget would often stop it early, so give it a slower clock.
#
#   scripts/demo.sh                                   # binaries from ./build
#   BUILD_DIR=build-dds scripts/demo.sh
#   RATE=4 SOLVER=config/solver/cpu.yaml scripts/demo.sh
#
# Exit code: tma-plant's (0 when every aircraft landed or left with no separation loss).
set -euo pipefail
cd "$(dirname "$0")/.."

build="${BUILD_DIR:-build}"
rate="${RATE:-10}"
solver="${SOLVER:-config/solver/test.yaml}"
domain="${DDS_DOMAIN:-42}"
out="${OUT_DIR:-out/demo}"
advisord="$build/tools/tma-advisord/tma-advisord"
plant="$build/tools/tma-plant/tma-plant"
for exe in "$advisord" "$plant"; do
  if [ ! -x "$exe" ]; then
    echo "demo: $exe not found; build first (scripts/build.sh $build) with Fast DDS installed" >&2
    exit 2
  fi
done
mkdir -p "$out"

"$advisord" config/service/advisord.yaml --solver "$solver" --domain "$domain" --rate "$rate" > "$out/advisord.log" 2>&1 &
advisord_pid=$!
# Whatever happens, stop the service cleanly (SIGINT) and reap it.
stop_advisord() {
  if kill -0 "$advisord_pid" 2> /dev/null; then
    kill -INT "$advisord_pid"
    wait "$advisord_pid" || true
  fi
}
trap stop_advisord EXIT

rc=0
# --network loopback: config/service/advisord.yaml's dds.network (every participant on 127.0.0.1).
"$plant" config/scenarios/mixed.yaml --solver "$solver" --domain "$domain" --network loopback --rate "$rate" \
  --out "$out" || rc=$?
stop_advisord
echo "demo: tma-plant exit code $rc; results in $out (results.json, trajectory.csv, advisord.log)"
exit "$rc"
