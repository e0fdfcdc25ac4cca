#!/usr/bin/env bash
# Copies the header-only dependencies the GPU build needs (Eigen, CLI11, nlohmann/json) into .deps/
# (ignored by git) so they travel to the GPU machine, which reaches no package registry.
set -euo pipefail
cd "$(dirname "$0")/.."
rm -rf .deps && mkdir -p .deps/include .deps/share/cmake .deps/share/eigen3
cp -r /usr/include/eigen3 .deps/include/
cp -r /usr/share/eigen3/cmake .deps/share/eigen3/
cp -r /usr/include/CLI .deps/include/
cp -r /usr/share/cmake/CLI11 .deps/share/cmake/
cp -r /usr/include/nlohmann .deps/include/
cp -r /usr/share/cmake/nlohmann_json .deps/share/cmake/
