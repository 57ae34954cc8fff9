#!/bin/sh
# run_all.sh: the benchmark suite in one command. Builds nothing: runs pl_benchsuite (from the
# build folder), checks that every CSV is well formed, and draws the PNG charts.
#   scripts/bench/run_all.sh [--quick] [--out DIR] [--bin PATH] [--no-charts]
# --quick: the reduced set for CI (about a minute); default out/bench/. Charts need
# /usr/bin/python3 with matplotlib (python3-matplotlib); --no-charts skips them.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out="$root/out/bench"
quick=""
charts=1
bin=""
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick="--quick" ;;
    --out) out="$2"; shift ;;
    --bin) bin="$2"; shift ;;
    --no-charts) charts=0 ;;
    -h|--help) sed -n '2,6p' "$0"; exit 0 ;;
    *) echo "run_all.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift
done
if [ -z "$bin" ]; then
  for b in "$root"/build-bench/tests/bench/pl_benchsuite "$root"/build/tests/bench/pl_benchsuite; do
    if [ -x "$b" ]; then bin="$b"; break; fi
  done
fi
if [ -z "$bin" ] || [ ! -x "$bin" ]; then
  echo "run_all.sh: pl_benchsuite not found; build it: ninja -C build pl_benchsuite (or pass --bin)" >&2
  exit 1
fi
mkdir -p "$out"
rm -f "$out"/accuracy.csv "$out"/stability.csv "$out"/precision.csv "$out"/frame.csv
start=$(date +%s)
"$bin" all --out "$out" $quick
echo "run_all.sh: measured in $(( $(date +%s) - start )) s"
/usr/bin/python3 "$here/check_csv.py" $quick "$out"
if [ "$charts" = 1 ]; then
  /usr/bin/python3 "$here/charts.py" "$out"
fi
echo "run_all.sh: results in $out"
