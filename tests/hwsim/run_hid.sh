#!/usr/bin/env bash
# run_hid.sh (hwsim guest): `panolight run --input hid:usage=radial` on a uhid radial controller
# (Windows units: 100 per detent, inferred from the descriptor), real clock, headless display.
# The knob turns 12, turns back 5, clicks (axis -> elevation), turns 4, is unplugged for half a
# second, comes back and turns 3 more. check_trace.py asserts the detents plateaus, the axes, one
# disconnect, and that the player had the knob again within one second of its return.
# Needs PANOLIGHT_BIN, HWSIM_UHID_KNOB, HWSIM_CHECK_TRACE.
set -euo pipefail
. "${HWSIM_LIB:?}"
app=${PANOLIGHT_BIN:?}
knob=${HWSIM_UHID_KNOB:?}
check=${HWSIM_CHECK_TRACE:?}
work=${HWSIM_WORK:-/tmp}
[ -x "$app" ] || hwsim_fail "no panolight binary at $app (build the panolight target)"
trace="$work/run-hid-trace.jsonl"
unplugged_ms=500

hwsim_write_config "$work/hwsim.toml"
rm -f "$trace"
# The knob comes first (the player refuses a knob that is absent at start); its plug waits
# until the player has opened it, and every later step is spaced so that the trace shows it.
"$knob" --type radial --per-detent 100 --detent-ms 10 --open-timeout-ms 120000 \
  plug wait 800 turn 12 wait 800 turn -5 wait 800 click wait 800 turn 4 wait 800 \
  unplug wait "$unplugged_ms" plug turn 3 wait 1000 > "$work/knob-run.txt" &
knob_pid=$!
for i in $(seq 1 100); do ls /sys/class/hidraw/ 2>/dev/null | grep -q hidraw && break; sleep 0.05; done
"$app" run --config "$work/hwsim.toml" --display headless --size 64x36 --clock real --duration 240 \
  --input "hid:usage=radial" --trace "$trace" > "$work/run-hid.log" 2>&1 &
pid=$!
HWSIM_APP_PID=$pid HWSIM_APP_LOG="$work/run-hid.log"
trap 'kill "$pid" "$knob_pid" 2>/dev/null || true' EXIT
wait "$knob_pid" || hwsim_fail "hwsim_uhid_knob failed: $(tail -n 3 "$work/knob-run.txt")"
hwsim_wait_trace_detents "$trace" 14 10
sleep 0.5
hwsim_app_alive
HWSIM_APP_PID=
kill -TERM "$pid"
status=0
wait "$pid" || status=$?
trap - EXIT
[ "$status" = 0 ] || { tail -n 20 "$work/run-hid.log"; hwsim_fail "panolight run exited $status"; }
python3 "$check" "$trace" --plateaus 0,12:az,7:az,11:el,14:el --disconnects 1 \
  --max-disconnect-s "$(awk -v ms="$unplugged_ms" 'BEGIN { print ms / 1000 + 1.0 }')"
echo "run_hid: PASS"
