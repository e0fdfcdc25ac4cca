#!/usr/bin/env bash
# Quick start, the main job: install dependencies, build, and run the advisory service
# (tma-advisord) against simulated traffic (tma-plant) on the report's mixed scenario
# (10 arrivals, 10 departures) over DDS on loopback, CPU backend, clock accelerated 10x.
# One line per update, then a summary (landed, exited, fuel, minimum separation).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh build
bash scripts/demo.sh "$@"
