#!/usr/bin/env bash
# The whole test suite: install dependencies, build, run every test; then the core, config
# and wind tests again under AddressSanitizer and UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh build
ctest --test-dir build --output-on-failure
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
cmake -S . -B build-asan "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTMA_SANITIZE=ON -DTMA_BUILD_TOOLS=OFF \
  -DTMA_DDS=OFF -DTMA_CUDA=OFF
cmake --build build-asan -j "$(nproc)" --target test_core test_config test_wind
# Every suite of the sanitized binaries, read from the binaries themselves (a list of names
# written here drifted: it missed LandingEnvelopeTest, AirTrack, Angles and the wind).
suites="$(for t in build-asan/tests/core/test_core build-asan/tests/config/test_config build-asan/tests/wind/test_wind; do
  "$t" --gtest_list_tests | grep -E '^[A-Za-z0-9_/]+\.$' | tr -d '.'
done | sort -u | paste -sd '|')"
ctest --test-dir build-asan --output-on-failure -R "^(${suites})\\."
