#!/usr/bin/env bash
# Installs what formflight needs (Debian packages, by name, only those missing), then
# configures and builds it in Release into ./build. Idempotent; quiet when all is present.
# Usage: bash tools/setup.sh            (from the repository root, as root or with sudo)
#        bash tools/setup.sh --tests    also what only the tests need: the live mode's end-to-end
#                                       tests (Chromium, Xvfb), the sanitizer/fuzz build (clang), the
#                                       style check (clang-format), the campaign cluster tests
#                                       (slurm-wlm, munge, GNU parallel),
#                                       and a configuration that requires the end-to-end tests
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  g++ cmake ninja-build pkg-config
  libeigen3-dev liberfa-dev libtomlplusplus-dev libcli11-dev
  libgtest-dev libgmock-dev libgeographiclib-dev libbenchmark-dev libboost-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libgl-dev libglm-dev libstb-dev libimgui-dev
  xplanet-images xplanet fonts-dejavu-core
  libplplot-dev plplot-driver-cairo
  libturbojpeg0-dev libglfw3-dev
)
with_tests=0
case "${1:-}" in
  "") ;;
  --tests) with_tests=1 ;;
  *) echo "setup: unknown option '$1' (usage: bash tools/setup.sh [--tests])" >&2; exit 2 ;;
esac
if [ "$with_tests" = 1 ]; then
  packages+=(python3 chromium chromium-driver xvfb xauth xdotool clang libclang-rt-14-dev clang-format slurm-wlm munge parallel)
  # Node.js and npm for the CesiumJS test, from Debian only where the machine has none: a machine
  # with another build of Node.js (which brings its own npm) cannot take Debian's npm beside it.
  command -v node >/dev/null 2>&1 || packages+=(nodejs)
  command -v npm >/dev/null 2>&1 || packages+=(npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs=$(nproc 2>/dev/null || echo 2)
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
# Configured again each time (a second or two): the end-to-end tests exist only when their
# programs were found at configuration, so a build tree made before --tests must look again.
# CesiumJS for the CZML interop test (label "interop"), from the npm registry into build/cesium.
if [ "$with_tests" = 1 ] && [ ! -d build/cesium/node_modules/cesium ]; then
  mkdir -p build/cesium
  npm install --prefix build/cesium --no-audit --no-fund --loglevel=error cesium@1.148.0 >/dev/null
fi
cmake -S . -B build -DFORMFLIGHT_REQUIRE_E2E=$([ "$with_tests" = 1 ] && echo ON || echo OFF) >/dev/null
if ! cmake --build build --parallel "$jobs" >build/build.log 2>&1; then
  cat build/build.log
  echo "setup: build failed (log: build/build.log)" >&2
  exit 1
fi
