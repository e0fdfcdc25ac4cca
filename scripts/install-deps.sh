#!/usr/bin/env bash
# Installs every build and test dependency of tma-advisor from Debian packages.
# Idempotent and non-interactive: packages already present are skipped by apt.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libspdlog-dev libfmt-dev libyaml-cpp-dev
  nlohmann-json3-dev libcli11-dev libgeographiclib-dev zlib1g-dev libcairo2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools openjdk-17-jre-headless cpp gcc
  libcpp-httplib-dev  # tma-display's HTTP server
  cyclonedds-dev cyclonedds-tools libcycloneddsidl0  # tests/interop: a client on another DDS vendor (0.10.2)
  chromium            # tma-display's browser test (headless; driven by playwright-core)
  openssl             # scripts/dds-security.sh: the DDS-Security CA, certificates and signed permissions
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
else
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  echo "install-deps: installing ${missing[*]}"
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The browser test's npm package (playwright-core, pinned by its package-lock.json; it
# drives the Debian chromium above and downloads no browser). Skipped without npm: the
# test then skips and says why.
browser_test="tests/display/browser"
cd "$(dirname "$0")/.."
if command -v npm > /dev/null; then
  if [ ! -d "$browser_test/node_modules/playwright-core" ] || [ "$browser_test/package-lock.json" -nt "$browser_test/node_modules" ]; then
    echo "install-deps: npm ci in $browser_test"
    (cd "$browser_test" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --silent)
  fi
else
  echo "install-deps: npm not found: the browser test of tma-display will skip (install Node.js 18+ and npm)"
fi
