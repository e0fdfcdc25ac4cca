#!/usr/bin/env bash
# Fuzzes the readers of what users and data sets hand the tools (issue 20; tests/fuzz):
# builds the libFuzzer targets with clang, AddressSanitizer and UndefinedBehaviorSanitizer
# in build-fuzz, then runs each for SECONDS (default 120) from its committed corpus. A crash
# leaves its input in out/fuzz/<target>/ (crash-*, leak-*, timeout-*) and fails the run:
# fix the reader, then add the input to tests/fuzz/corpus/<target>/ so the suite keeps it.
#
#   bash scripts/fuzz.sh [SECONDS] [TARGET ...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-120}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(traffic_text swim_flight solver_yaml airport_yaml state_sample)
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
cmake -S . -B build-fuzz "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DTMA_FUZZ=ON -DTMA_CUDA=OFF -DTMA_BUILD_TOOLS=ON > /dev/null
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]/#/fuzz_}"
status=0
for t in "${targets[@]}"; do
  out="out/fuzz/$t"
  mkdir -p "$out/corpus"
  echo "== $t: $seconds s"
  # The committed corpus seeds it; what it finds grows in out/ (never in the repository).
  if ! build-fuzz/tests/fuzz/"fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$out/" -print_final_stats=1 "$out/corpus" "tests/fuzz/corpus/$t" > "$out/log.txt" 2>&1; then
    status=1
    echo "fuzz: $t failed (log $out/log.txt):"
    grep -E "ERROR|SUMMARY|Test unit written" "$out/log.txt" | head -5
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$out/log.txt" || true
  grep -E "cov: [0-9]+" "$out/log.txt" | tail -1 || true
done
exit "$status"
