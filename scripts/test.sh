#!/usr/bin/env bash
# test.sh: sets up (apt-get) and runs panolight's whole test suite through CTest:
#   1. the default build (RelWithDebInfo): every label, the hardware-simulation lane included;
#   2. the `asan` preset (ASan + UBSan): the suite again, without the hwsim and fuzz lanes;
#   3. the `fuzz` preset (clang + libFuzzer): each fuzz target briefly on its corpus.
# Usage: scripts/test.sh [--quick]   (--quick: the default build only)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
quick=0
[ "${1:-}" = "--quick" ] && quick=1
jobs=$(nproc)

scripts/setup.sh --no-build
if [ -x scripts/hwsim/setup.sh ] && [ "$quick" = 0 ]; then
  scripts/hwsim/setup.sh
fi

status=0
echo "== default build"
cmake --preset default
cmake --build --preset default -j"$jobs"
ctest --preset default -j"$jobs" || status=1

if [ "$quick" = 0 ]; then
  echo "== asan + ubsan build"
  cmake --preset asan
  cmake --build --preset asan -j"$jobs"
  ctest --preset asan -j"$jobs" || status=1
  if grep -q 'PANOLIGHT_FUZZ' CMakeLists.txt && [ -d tests/fuzz ]; then
    echo "== fuzz build"
    cmake --preset fuzz
    cmake --build --preset fuzz -j"$jobs" --target fuzzers
    ctest --preset fuzz || status=1
  fi
fi
exit $status
