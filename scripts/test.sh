#!/usr/bin/env bash
# test.sh: sets up (apt-get) and runs panolight's whole test suite through CTest:
#   1. the default build (RelWithDebInfo): every label, the hardware-simulation lane included;
#   2. the `asan` preset (ASan + UBSan): the suite again, without the hwsim and fuzz lanes;
#   3. the `tsan` preset (ThreadSanitizer): the same suite as asan;
#   4. the `fuzz` preset (clang + libFuzzer): each fuzz target 60 s on its corpus, and its regressions.
# Usage: scripts/test.sh [--quick]   (--quick: the default build only)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
quick=0
[ "${1:-}" = "--quick" ] && quick=1
jobs=$(nproc)

scripts/setup.sh --no-build
gpiod2_prefix=""
if [ -x scripts/hwsim/setup.sh ] && [ "$quick" = 0 ]; then
  scripts/hwsim/setup.sh
  # libgpiod 2.x built from Debian 13's source package, for the hwsim.v2.* tests (docs/hwsim.md).
  scripts/hwsim/setup-gpiod2.sh
  gpiod2_prefix=$(scripts/hwsim/setup-gpiod2.sh --print-prefix)
fi

status=0
echo "== default build"
cmake --preset default ${gpiod2_prefix:+-DPANOLIGHT_HWSIM_GPIOD2_PREFIX=$gpiod2_prefix}
cmake --build --preset default -j"$jobs"
ctest --preset default -j"$jobs" || status=1

if [ "$quick" = 0 ]; then
  echo "== asan + ubsan build"
  cmake --preset asan
  cmake --build --preset asan -j"$jobs"
  ctest --preset asan -j"$jobs" || status=1
  echo "== tsan build"
  cmake --preset tsan
  cmake --build --preset tsan -j"$jobs"
  ctest --preset tsan -j"$jobs" || status=1
  if grep -q 'PANOLIGHT_FUZZ' CMakeLists.txt && [ -d tests/fuzz ]; then
    echo "== fuzz build"
    cmake --preset fuzz
    cmake --build --preset fuzz -j"$jobs" --target fuzzers
    ctest --preset fuzz -j"$jobs" || status=1
  fi
fi
exit $status
