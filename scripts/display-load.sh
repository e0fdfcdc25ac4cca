#!/usr/bin/env bash
# tma-display's load measurement (issue 19): 40 aircraft at a 20x clock over DDS, the page in
# headless Chromium; prints what the page drew and the display's CPU share
# (tests/display/browser/load_check.mjs says what it measures). Usage:
#   scripts/display-load.sh [build dir (default build)] [extra load_check.mjs options]
# e.g. --domain 151 (default), --rate 20, --max-cpu-pct 5, --out DIR (default out/display-load).
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${1:-build}"
shift || true
exec node tests/display/browser/load_check.mjs --display "$dir/tools/tma-display/tma-display" \
  --advisord "$dir/tools/tma-advisord/tma-advisord" --plant "$dir/tools/tma-plant/tma-plant" \
  --source "$PWD" --out out/display-load "$@"
