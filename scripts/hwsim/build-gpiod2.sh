#!/usr/bin/env bash
# build-gpiod2.sh: the second panolight build of the hwsim lane, configured against libgpiod 2.x
# (built from Debian 13's source by setup-gpiod2.sh), warnings as errors. Builds only what the
# guest runs (panolight and hwsim_input_events), then checks that the result really is the v2
# path: pl_input compiled with PL_GPIOD_V2=1 and the binaries linked to the prefix's
# libgpiod.so.3 through their RUNPATH (the guest runs them straight from the build tree).
# CTest runs it as hwsim.v2.build, the setup fixture of the hwsim.v2.* tests.
#
# Usage: scripts/hwsim/build-gpiod2.sh PREFIX SOURCE_DIR BUILD_DIR [BUILD_TYPE] [CXX]
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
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
mkdir -p "$build"
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
# ccache (Debian's ccache package) keeps the second build cheap after its first run, also in a
# fresh clone: its cache lives in the hwsim cache, next to the libgpiod prefix.
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_DIR=${CCACHE_DIR:-${PANOLIGHT_HWSIM_CACHE:-${XDG_CACHE_HOME:-/var/cache}/panolight-hwsim}/ccache-gpiod2}
  export CCACHE_BASEDIR=$src CCACHE_NOHASHDIR=1
  mkdir -p "$CCACHE_DIR"
  ccache -M 2G >/dev/null
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$src" -B "$build" "${generator[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE="$build_type" \
    -DCMAKE_CXX_COMPILER="$cxx" -DPANOLIGHT_TESTS=ON -DPANOLIGHT_BENCH=OFF -DPANOLIGHT_WERROR=ON \
    -DPANOLIGHT_HWSIM_GPIOD2_PREFIX= > "$build/configure-gpiod2.log" 2>&1 ||
    { tail -n 30 "$build/configure-gpiod2.log" >&2; die "configure against libgpiod $version failed"; }
fi
grep -q "^GPIOD_VERSION:INTERNAL=$version" "$build/CMakeCache.txt" ||
  die "the v2 build found libgpiod $(sed -n 's/^GPIOD_VERSION:INTERNAL=//p' "$build/CMakeCache.txt"), not $version from $prefix"
jobs=${PANOLIGHT_HWSIM_BUILD_JOBS:-2}
cmake --build "$build" -j "$jobs" --target panolight hwsim_input_events ||
  die "building panolight against libgpiod $version failed"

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
stats=""
[ ${#launcher[@]} -gt 0 ] && stats=" (ccache: $(ccache -s 2>/dev/null | sed -n 's/^ *Hits: *\([0-9]*\) \/ *\([0-9]*\).*/\1 of \2 hits/p' | head -n 1))"
echo "build-gpiod2: panolight and hwsim_input_events built against libgpiod $version ($prefix) in $(elapsed) s$stats"
