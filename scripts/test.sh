#!/usr/bin/env bash
# test.sh: sets up (apt-get) and runs panolight's whole test suite through CTest:
#   1. the default build (Release, warnings as errors): every label, the hardware-simulation
#      lane and the POV-Ray truth check included;
#   2. the `asan` preset (ASan + UBSan): the suite again, without the hwsim and fuzz lanes;
#   3. the `tsan` preset (ThreadSanitizer): the same suite as asan;
#   4. the `fuzz` preset (clang + libFuzzer, -Werror): the whole tree; each fuzz target 60 s on its
#      corpus, its regressions, and (in the same ctest) the unit tests of this clang build.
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
# run_tests PRESET DIR: ctest -j for one stage. Its per-test seconds go to DIR/ctest-times.xml
# (JUnit) and the stage's slowest tests are printed after it. When PANOLIGHT_CTEST_COSTS names a
# folder (.ci/run sets one beside the compiler cache), the previous run's CTest timings
# (CTestCostData.txt) are put in the build tree first and saved after: ctest then starts the
# longest tests first, so that -j is not left running one long test alone at the end.
run_tests() {
  local preset=$1 dir=$here/$2 costs=${PANOLIGHT_CTEST_COSTS:-} rc=0
  if [ -n "$costs" ] && [ -f "$costs/$preset.txt" ]; then
    mkdir -p "$dir/Testing/Temporary"
    cp "$costs/$preset.txt" "$dir/Testing/Temporary/CTestCostData.txt"
  fi
  ctest --preset "$preset" -j"$jobs" --output-junit "$dir/ctest-times.xml" || rc=1
  if [ -n "$costs" ] && [ -f "$dir/Testing/Temporary/CTestCostData.txt" ]; then
    mkdir -p "$costs" && cp "$dir/Testing/Temporary/CTestCostData.txt" "$costs/$preset.txt"
  fi
  /usr/bin/python3 - "$preset" "$dir/ctest-times.xml" <<'PY' || true
import sys, xml.etree.ElementTree as ET
cases = [(float(c.get("time", 0)), c.get("name")) for c in ET.parse(sys.argv[2]).iter("testcase")]
cases.sort(reverse=True)
print("== %s tests: %d, %.0f s summed; slowest: %s" % (sys.argv[1], len(cases), sum(t for t, _ in cases),
      ", ".join("%s %.0f s" % (n, t) for t, n in cases[:8])))
PY
  return $rc
}
# trim_corpora DIR BIN: a corpus kept between runs (PANOLIGHT_FUZZ_CORPUS) grows with each one;
# past 4000 files, a target's folder is merged down to the inputs that add coverage
# (libFuzzer's -merge=1), so that loading it stays a small part of the target's time.
trim_corpora() {
  local dir=$1 bin=$2 t
  for t in "$dir"/*/; do
    t=${t%/}
    [ "$(find "$t" -type f | wc -l)" -gt 4000 ] || continue
    [ -x "$bin/$(basename "$t")" ] || continue
    rm -rf "$t.merged" && mkdir -p "$t.merged"
    "$bin/$(basename "$t")" -merge=1 -timeout=10 -rss_limit_mb=2048 "$t.merged" "$t" >/dev/null 2>&1 &&
      rm -rf "$t" && mv "$t.merged" "$t" && echo "== fuzz corpus $(basename "$t") merged"
  done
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
echo "== ccache so far: $(ccache_line)"
run_tests default build || status=1
stage_done "default tests"

if [ "$quick" = 0 ]; then
  echo "== asan + ubsan build"
  cmake --preset asan
  cmake --build --preset asan -j"$jobs"
  stage_done "asan build"
  echo "== ccache so far: $(ccache_line)"
  run_tests asan build-asan || status=1
  stage_done "asan tests"
  echo "== tsan build"
  cmake --preset tsan
  cmake --build --preset tsan -j"$jobs"
  stage_done "tsan build"
  echo "== ccache so far: $(ccache_line)"
  run_tests tsan build-tsan || status=1
  stage_done "tsan tests"
  echo "== fuzz build"
  cmake --preset fuzz ${PANOLIGHT_FUZZ_CORPUS:+-DPANOLIGHT_FUZZ_CORPUS=$PANOLIGHT_FUZZ_CORPUS}
  # The whole tree too, not only the fuzzers: clang's -Werror build of everything (issue 13: any
  # build type builds on GCC 12 and on clang), and its unit tests below.
  cmake --build --preset fuzz -j"$jobs" --target all fuzzers
  stage_done "fuzz build"
  echo "== ccache so far: $(ccache_line)"
  # The fuzz preset runs the fuzz targets and this clang build's unit tests in one ctest: seven
  # 60 s targets on two cores leave one core idle for the last round, and the unit tests fill it.
  [ -n "${PANOLIGHT_FUZZ_CORPUS:-}" ] && trim_corpora "$PANOLIGHT_FUZZ_CORPUS" build-fuzz/tests/fuzz
  run_tests fuzz build-fuzz || status=1
  stage_done "fuzz tests"
fi
echo "== times (total $(( $(date +%s) - t0 )) s): ${times[*]/%/;}"
echo "== ccache: $(ccache_line)"
exit $status
