#!/usr/bin/env bash
# test.sh: sets up (apt-get) and runs panolight's whole test suite through CTest:
#   1. the default build (Release, warnings as errors): every label, the hardware-simulation
#      lane and the POV-Ray truth check included;
#   2. the `asan` preset (ASan + UBSan): the suite again, without the hwsim and fuzz lanes;
#   3. the `tsan` preset (ThreadSanitizer): the same suite as asan;
#   4. the `fuzz` preset (clang + libFuzzer): each fuzz target 60 s on its corpus, and its regressions.
# Usage: scripts/test.sh [--quick]   (--quick: the default build only)
# Each stage prints its seconds, and the summary at the end lists them (docs/ci.md).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
quick=0
[ "${1:-}" = "--quick" ] && quick=1
jobs=$(nproc)
t0=$(date +%s)
t_stage=$t0
times=()
stage_done() { # NAME: records the seconds since the last stage ended
  local now; now=$(date +%s)
  times+=("$1 $((now - t_stage)) s")
  echo "== $1: $((now - t_stage)) s"
  t_stage=$now
}
ccache_line() { command -v ccache >/dev/null && ccache -s 2>/dev/null | grep -E '^ *(Hits|Misses):' | tr -s ' ' | tr '\n' ' '; }

scripts/setup.sh --no-build
gpiod2_prefix=""
if [ -x scripts/hwsim/setup.sh ] && [ "$quick" = 0 ]; then
  scripts/hwsim/setup.sh
  # libgpiod 2.x built from Debian 13's source package, for the hwsim.v2.* tests (docs/hwsim.md).
  scripts/hwsim/setup-gpiod2.sh
  gpiod2_prefix=$(scripts/hwsim/setup-gpiod2.sh --print-prefix)
fi
stage_done "setup"

status=0
echo "== default build"
cmake --preset default ${gpiod2_prefix:+-DPANOLIGHT_HWSIM_GPIOD2_PREFIX=$gpiod2_prefix}
cmake --build --preset default -j"$jobs"
stage_done "default build"
ctest --preset default -j"$jobs" || status=1
stage_done "default tests"

if [ "$quick" = 0 ]; then
  echo "== asan + ubsan build"
  cmake --preset asan
  cmake --build --preset asan -j"$jobs"
  stage_done "asan build"
  ctest --preset asan -j"$jobs" || status=1
  stage_done "asan tests"
  echo "== tsan build"
  cmake --preset tsan
  cmake --build --preset tsan -j"$jobs"
  stage_done "tsan build"
  ctest --preset tsan -j"$jobs" || status=1
  stage_done "tsan tests"
  echo "== fuzz build"
  cmake --preset fuzz
  cmake --build --preset fuzz -j"$jobs" --target fuzzers
  stage_done "fuzz build"
  ctest --preset fuzz -j"$jobs" || status=1
  stage_done "fuzz tests"
fi
echo "== times (total $(( $(date +%s) - t0 )) s): ${times[*]/%/;}"
echo "== ccache: $(ccache_line)"
exit $status
