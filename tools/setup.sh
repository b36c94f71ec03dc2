#!/usr/bin/env bash
# Installs what formflight needs (Debian packages, by name, only those missing), then
# configures and builds it in Release into ./build. Idempotent; quiet when all is present.
# Usage: bash tools/setup.sh            (from the repository root, as root or with sudo)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  g++ cmake ninja-build pkg-config
  libeigen3-dev liberfa-dev libtomlplusplus-dev libcli11-dev
  libgtest-dev libgmock-dev libgeographiclib-dev libbenchmark-dev libboost-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libgl-dev libglm-dev libstb-dev libimgui-dev
  xplanet-images fonts-dejavu-core
  libplplot-dev plplot-driver-cairo
  libcpp-httplib-dev libturbojpeg0-dev libglfw3-dev
  clang libclang-rt-14-dev
)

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
if ! cmake --build build --parallel "$jobs" >build/build.log 2>&1; then
  cat build/build.log
  echo "setup: build failed (log: build/build.log)" >&2
  exit 1
fi
