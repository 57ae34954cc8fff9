#!/usr/bin/env bash
# build-gpiod2.sh: the second panolight build of the hwsim lane, configured against libgpiod 2.x
# (built from Debian 13's source by setup-gpiod2.sh), warnings as errors. Builds only what the
# guest runs (panolight and hwsim_input_events), then checks that the result really is the v2
# path: pl_input compiled with PL_GPIOD_V2=1 and the binaries linked to the prefix's
# libgpiod.so.3 through their RUNPATH (the guest runs them straight from the build tree).
# The main build runs it as its target hwsim_gpiod2 (in ALL, after panolight, so that ccache
# holds every object that does not see gpiod.h); --check (CTest hwsim.v2.binaries, the setup
# fixture of the hwsim.v2.* tests) builds nothing: it fails when the v2 build is missing or out
# of date, so the timed lane never compiles.
#
# Usage: scripts/hwsim/build-gpiod2.sh [--check] PREFIX SOURCE_DIR BUILD_DIR [BUILD_TYPE] [CXX]
set -euo pipefail
check_only=0
if [ "${1:-}" = --check ]; then check_only=1; shift; fi
[ $# -ge 3 ] || { sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
prefix=$1 src=$2 build=$3 build_type=${4:-RelWithDebInfo} cxx=${5:-c++}
die() { echo "build-gpiod2: error: $*" >&2; exit 1; }
t_start=$(date +%s.%N)
elapsed() { awk -v a="$t_start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.0f", b - a }'; }

pc="$prefix/lib/pkgconfig/libgpiod.pc"
[ -s "$pc" ] || die "no $pc (run scripts/hwsim/setup-gpiod2.sh)"
version=$(sed -n 's/^Version: *//p' "$pc")
case "$version" in 2.*) ;; *) die "$pc says version '$version', not 2.x" ;; esac

# Only the prefix's pkg-config folder first: the top-level find_package/pkg_check_modules must
# pick libgpiod 2 there and everything else from the system as in the main build.
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}"
targets=(panolight hwsim_input_events)
check_current() { # the v2 build exists and ninja has nothing left to do in it
  [ -f "$build/CMakeCache.txt" ] && [ -f "$build/build.ninja" ] ||
    die "no v2 build in $build (build the main tree's target hwsim_gpiod2: cmake --build --preset default)"
  # Stale binaries would test old code. ninja's dry run (-n) cannot tell: it always lists the
  # glob re-check and the CMake re-run behind it. So ninja runs for real and must do nothing
  # but that check; a compile or link step means the build step was skipped (the binaries are
  # current afterwards, but this run fails, so that the cost shows where it belongs).
  out=$(ninja -C "$build" "${targets[@]}" 2>&1) || die "ninja in $build failed: $(printf '%s\n' "$out" | tail -n 20)"
  steps=$(printf '%s\n' "$out" | grep -cE '(Building|Linking) ' || true)
  [ "$steps" = 0 ] ||
    die "the v2 build in $build was out of date ($steps compile/link steps ran now; build the main tree's target hwsim_gpiod2)"
}

build_tree() { # configure (once) and build the two targets
  mkdir -p "$build"
  # ccache (Debian's ccache package): the same cache as the main build (its default folder, the
  # same CCACHE_BASEDIR and compiler lines, this tree at the same depth), so only what includes
  # gpiod.h compiles again, also after a change to many files. It had a cache of its own under
  # <hwsim cache>/ccache-gpiod2, cold after each such change: 197 s in the timed lane.
  launcher=()
  if command -v ccache >/dev/null; then
    export CCACHE_BASEDIR=$src CCACHE_NOHASHDIR=1
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi
  if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S "$src" -B "$build" -G Ninja "${launcher[@]}" -DCMAKE_BUILD_TYPE="$build_type" \
      -DCMAKE_CXX_COMPILER="$cxx" -DPANOLIGHT_TESTS=ON -DPANOLIGHT_BENCH=OFF -DPANOLIGHT_WERROR=ON \
      -DPANOLIGHT_HWSIM_GPIOD2_PREFIX= > "$build/configure-gpiod2.log" 2>&1 ||
      { tail -n 30 "$build/configure-gpiod2.log" >&2; die "configure against libgpiod $version failed"; }
  fi
  jobs=${PANOLIGHT_HWSIM_BUILD_JOBS:-2}
  cmake --build "$build" -j "$jobs" --target "${targets[@]}" ||
    die "building panolight against libgpiod $version failed"
}

if [ "$check_only" = 1 ]; then check_current; else build_tree; fi
grep -q "^GPIOD_VERSION:INTERNAL=$version" "$build/CMakeCache.txt" ||
  die "the v2 build found libgpiod $(sed -n 's/^GPIOD_VERSION:INTERNAL=//p' "$build/CMakeCache.txt"), not $version from $prefix"

# The v2 path for real: the define, the library and where it is loaded from.
grep -rqs -- '-DPL_GPIOD_V2=1' "$build/build.ninja" "$build/platform/input" 2>/dev/null ||
  die "pl_input was not compiled with PL_GPIOD_V2=1"
for exe in "$build/tests/hwsim/hwsim_input_events" "$build/firmware_app/panolight"; do
  [ -x "$exe" ] || die "$exe was not built"
  readelf -d "$exe" | grep -q 'NEEDED.*libgpiod\.so\.3' || die "$exe does not link libgpiod.so.3"
  resolved=$(ldd "$exe" | sed -n 's/.*libgpiod\.so\.3 => \([^ ]*\).*/\1/p')
  [ "$(readlink -f "$resolved")" = "$(readlink -f "$prefix/lib/libgpiod.so.3")" ] ||
    die "$exe loads libgpiod.so.3 from '$resolved', not from $prefix/lib"
done
if [ "$check_only" = 1 ]; then
  echo "build-gpiod2: $build is up to date: panolight and hwsim_input_events with PL_GPIOD_V2=1, libgpiod.so.3 from $prefix/lib"
else
  echo "build-gpiod2: panolight and hwsim_input_events built against libgpiod $version ($prefix) in $(elapsed) s"
fi
