#!/usr/bin/env bash
# Installs every Debian 12 package bipednav needs to build, test, benchmark and render.
# Idempotent: packages already present are skipped by apt; safe to run again.
# `--fuzz` adds Debian's clang 14 and libFuzzer for the fuzz targets (scripts/fuzz.sh).
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libmujoco-dev            # MuJoCo 2.2.2: world, mj_ray, rendering
  libembree-dev            # Embree 3: the default sensor ray-casting backend
  libeigen3-dev            # linear algebra everywhere in nav/
  libpcl-dev               # voxel grid, KD-trees, cloud containers
  libnlopt-cxx-dev         # TEB optimisation
  libosmesa6-dev           # headless OpenGL context for rendering
  liburdfdom-dev           # robot description for the nav side
  libyaml-cpp-dev          # scenario files
  libboost-dev             # Boost.Random (ziggurat normal) for sensor noise, header-only
  nlohmann-json3-dev       # metrics and the Digit JSON API
  libcli11-dev             # command line
  libgtest-dev libgmock-dev googletest
  libbenchmark-dev         # benchmarks
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev  # MP4 encoding
  libpng-dev               # figures
  libwebsocketpp-dev libboost-system-dev libasio-dev  # Digit JSON API over WebSocket
  ffmpeg                   # ffprobe, for video tests only
  python3-matplotlib       # run cards (bipednav run --card): tools/card/run_card.py
  libzstd-dev zlib1g-dev   # MCAP recordings: zstd chunks, CRC-32
  dpkg-dev file            # the Debian package: cpack's dpkg-shlibdeps needs both
)
# node and npm run the MCAP/Foxglove reader tests (tests/foxglove, npm ci). Debian's nodejs and
# npm unless a node with npm is already installed (e.g. NodeSource's nodejs, which bundles npm
# and conflicts with Debian's npm package).
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  PACKAGES+=(nodejs npm)
fi
if [ "${1:-}" = "--fuzz" ]; then
  PACKAGES+=(clang-14 libfuzzer-14-dev)  # scripts/fuzz.sh: libFuzzer targets under fuzz/
fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
