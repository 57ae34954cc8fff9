#!/usr/bin/env bash
# scenarios_host.sh [--record] WORK SCENARIO[,SCENARIO...] [RUN_GUEST_OPTION...] -- COMMAND [ARG...]
# The host side of a shared guest boot (the hwsim.kms_* and hwsim.evdev_* tests): boots the guest
# once (scripts/hwsim/run-guest.sh --work WORK with the options given, e.g. a display device and
# --qmp) to run COMMAND, a guest script that runs the scenarios one after the other through
# guest-lib.sh's hwsim_run_scenarios, then checks each scenario here, where Python and the
# reference render cost a fraction of what they cost under TCG:
#   - WORK/SCENARIO/guest-status is 0 (its guest part passed; guest.log is printed);
#   - WORK/SCENARIO/check-args, if there: check_trace.py with those arguments;
#   - WORK/SCENARIO/screen.png, if there (a QMP screendump): the same frame rendered headless here
#     with the player arguments in WORK/SCENARIO/reference-args matches it within 1/255 on at most
#     0.1% of the pixels.
# Each verdict goes to WORK/SCENARIO/result (0 = pass) with its log in WORK/SCENARIO/result.log
# (tests/hwsim/scenario_result.sh prints them: one CTest test a scenario). Exit status: 0 when every
# scenario passed; with --record (the CTest fixture), 0 when the guest ran and every scenario has
# its verdict, whatever they are. Extra run-guest.sh options also come from HWSIM_RUN_GUEST_ARGS
# (the build folder to share). Needs the environment CTest sets (tests/hwsim/CMakeLists.txt).
set -euo pipefail
record=0
if [ "${1:-}" = --record ]; then record=1; shift; fi
work=${1:?work folder}
scenarios=${2:?scenario}
shift 2
guest_opts=()
while [ $# -gt 0 ] && [ "$1" != -- ]; do guest_opts+=("$1"); shift; done
[ "${1:-}" = -- ] && shift
[ $# -gt 0 ] || { echo "scenarios_host.sh: no guest command after --" >&2; exit 2; }
root=$(cd "$(dirname "$0")/../.." && pwd)
read -r -a extra <<< "${HWSIM_RUN_GUEST_ARGS:-}"
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

mkdir -p "$work"
for one in ${scenarios//,/ }; do rm -rf "${work:?}/$one"; done
t0=$(now)
guest=0
"$root/scripts/hwsim/run-guest.sh" --timeout 400 --work "$work" ${guest_opts[@]+"${guest_opts[@]}"} \
  ${extra[@]+"${extra[@]}"} "$@" || guest=$?
echo "scenarios_host: guest ($scenarios) finished with status $guest after $(since "$t0") s" \
  "($(grep -o 'scenario [^ ]*: status [0-9]* in [0-9.]* s' "$work/console.log" 2>/dev/null | tr '\n' ';'))"

check_scenario() { # SCENARIO: the host's part; prints what it finds, fails on the first problem
  local one=$1 dir="$work/$1" status args
  [ -f "$dir/guest-status" ] || { echo "FAIL: the guest did not run scenario $one (guest status $guest)"; return 1; }
  status=$(cat "$dir/guest-status")
  cat "$dir/guest.log"
  [ "$status" = 0 ] || { echo "FAIL: scenario $one failed in the guest (status $status)"; return 1; }
  if [ -f "$dir/check-args" ]; then
    mapfile -t args < "$dir/check-args"
    /usr/bin/python3 "${HWSIM_CHECK_TRACE:?}" "${args[@]}" || { echo "FAIL: check_trace.py ${args[*]}"; return 1; }
  fi
  [ -f "$dir/screen.png" ] || { echo "scenarios_host: $one: PASS"; return 0; }
  [ -f "$dir/reference-args" ] || { echo "FAIL: $one has a screendump but no reference-args"; return 1; }
  mapfile -t args < "$dir/reference-args"
  # The reference: the same player, scene, config, view and size, headless on the host. The
  # guest's CPU has no AVX/FMA (run-guest.sh), so llvmpipe here takes the same SSE4.1 code paths:
  # with AVX2 and FMA 1.6% of the pixels differed by 1/255 (rounding), with this 0.016%. It draws
  # into a pbuffer (PANOLIGHT_HEADLESS_PBUFFER=1), which Mesa rasterizes in the scanout buffer's
  # orientation (y-inverted against an FBO): against the FBO the mesh view pass's interpolated
  # coordinates rounded 19 of 76800 pixels differently (one by 2/255); against the pbuffer none.
  PANOLIGHT_HEADLESS_PBUFFER=1 GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 "${PANOLIGHT_BIN:?}" run "${args[@]}" \
    --display headless --input none --clock real --frames 3 --screenshot "2:$dir/reference.png" \
    > "$dir/reference.log" 2>&1 || { cat "$dir/reference.log"; echo "FAIL: the headless reference"; return 1; }
  # At most 0.1% of the pixels differ, by at most 1/255 (issue 14's bound).
  "${HWSIM_COMPARE_SCREEN:?}" "$dir/screen.png" "$dir/reference.png" 1 0.001 ||
    { echo "FAIL: what the screen showed differs from the headless frame"; return 1; }
  echo "scenarios_host: $one: PASS"
}

failed=
t1=$(now)
for one in ${scenarios//,/ }; do
  mkdir -p "$work/$one"
  status=0
  check_scenario "$one" > "$work/$one/result.log" 2>&1 || status=$?
  echo "$status" > "$work/$one/result"
  [ "$record" = 1 ] || cat "$work/$one/result.log"
  [ "$status" = 0 ] || failed="$failed $one"
done
echo "scenarios_host: $scenarios: ${failed:+failed:$failed}${failed:-all passed} (host checks $(since "$t1") s)"
if [ "$record" = 1 ]; then
  # The fixture fails only when the guest did not run the job at all (no verdicts to read).
  case "$guest" in 0|1) exit 0 ;; *) exit "$guest" ;; esac
fi
[ -z "$failed" ]
