#!/usr/bin/env bash
# setup.sh: installs panolight's build and test dependencies from Debian (apt-get) and builds it.
# Usage: scripts/setup.sh [--no-build] [--build-dir DIR] [--preset NAME]
#   default: a user's plain Release build in build/ (no warnings as errors);
#   --preset NAME: the developers' preset instead (CMakePresets.json: default, asan, ...).
# Safe to run again: apt-get skips what is installed, CMake rebuilds only what changed.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build_dir="$here/build"
do_build=1
preset=""
while [ $# -gt 0 ]; do
  case "$1" in
    --no-build) do_build=0 ;;
    --build-dir) build_dir="$2"; shift ;;
    --preset) preset="$2"; shift ;;
    *) echo "setup.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift
done

# Build tools and libraries (-dev), the Mesa runtime for headless EGL (llvmpipe), Xvfb for the
# X11 tests, and the tools the tests, the content generator and the truth cases use (povray).
packages=(
  build-essential cmake ninja-build pkg-config clang libclang-rt-14-dev ccache
  libegl-dev libgles-dev libgbm-dev libdrm-dev libegl-mesa0 libgl1-mesa-dri libgles2
  libopenimageio-dev openimageio-tools libpng-dev libjpeg62-turbo-dev libglm-dev libtomlplusplus-dev libcli11-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libgpiod-dev gpiod libhidapi-dev libevdev-dev libudev-dev libsystemd-dev libx11-dev
  xvfb xauth x11-apps imagemagick python3 python3-numpy python3-pil python3-matplotlib systemd dpkg-dev file
  povray
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup.sh: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [ "$do_build" = 1 ] && [ -n "$preset" ]; then
  cd "$here"
  cmake --preset "$preset"
  cmake --build --preset "$preset" -j"$(nproc)"
elif [ "$do_build" = 1 ]; then
  cmake -S "$here" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build_dir" -j"$(nproc)"
fi
