#!/usr/bin/env bash
# Quick start, the main job: install dependencies, build, and run the report's mixed
# scenario (10 arrivals, 10 departures) in closed loop on the CPU with the built-in A320.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh build
./build/tools/tma-sim/tma-sim config/scenarios/mixed.yaml --solver config/solver/cpu.yaml --out out/mixed "$@"
