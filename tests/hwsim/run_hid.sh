#!/usr/bin/env bash
# run_hid.sh (hwsim guest): `panolight run --input hid:usage=radial` on a uhid radial controller
# (Windows units: 100 per detent, inferred from the descriptor), real clock, headless display.
# The knob turns 1, then 12, turns back 5, clicks (axis -> elevation), turns 4, is unplugged for
# half a second, comes back and turns 3 more. check_trace.py asserts the detents plateaus, the axes, one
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
hwsim_write_scene "$work/scene.toml"
rm -f "$trace"
# The knob comes first (the player refuses a knob that is absent at start); its plug waits
# until the player has opened it, then it holds until the player presents frames ($work/go),
# and every later step is spaced so that the trace shows it.
rm -f "$work/go" "$work/go2" "$work/done"
"$knob" --type radial --per-detent 100 --detent-ms 10 --open-timeout-ms 120000 \
  plug wait-file "$work/go" turn 1 wait-file "$work/go2" turn 12 wait 800 turn -5 wait 800 click wait 800 \
  turn 4 wait 800 unplug wait "$unplugged_ms" plug turn 3 wait-file "$work/done" \
  > "$work/knob-run.txt" &
knob_pid=$!
# Up to 30 s: at load average 14 the device once took longer than the 5 s this used to wait, and
# the player, started too early, found no knob.
for i in $(seq 1 600); do ls /sys/class/hidraw/ 2>/dev/null | grep -q hidraw && break; sleep 0.05; done
ls /sys/class/hidraw/ 2>/dev/null | grep -q hidraw ||
  hwsim_fail "no hidraw node 30 s after the knob's plug: $(tail -n 2 "$work/knob-run.txt")"
"$app" run --config "$work/hwsim.toml" --scene "$work/scene.toml" --display headless --size 64x36 --clock real --duration 240 \
  --input "hid:usage=radial" --trace "$trace" > "$work/run-hid.log" 2>&1 &
pid=$!
HWSIM_APP_PID=$pid HWSIM_APP_LOG="$work/run-hid.log"
trap 'touch "$work/done"; kill "$pid" "$knob_pid" 2>/dev/null || true' EXIT
hwsim_wait_trace_frames "$trace" 240
hwsim_wait_warm_up "$work/run-hid.log" 240
sleep 2 # past the first frames, which run cold code slowly under TCG
touch "$work/go"
# The first detent alone: the first recompute after start runs cold code (~2 s under TCG).
hwsim_wait_trace_detents "$trace" 1 30
sleep 0.6
touch "$work/go2"
hwsim_wait_trace_detents "$trace" 15 30
kill -0 "$knob_pid" 2>/dev/null || hwsim_fail "hwsim_uhid_knob stopped early: $(tail -n 3 "$work/knob-run.txt")"
sleep 0.6
hwsim_stop_app
status=$hwsim_app_status
trap - EXIT
touch "$work/done"
wait "$knob_pid" || hwsim_fail "hwsim_uhid_knob failed: $(tail -n 3 "$work/knob-run.txt")"
[ "$status" = 0 ] || { tail -n 20 "$work/run-hid.log"; hwsim_fail "panolight run exited $status"; }
hwsim_python "$check" "$trace" --plateaus 0,1:az,13:az,8:az,12:el,15:el --disconnects 1 \
  --max-disconnect-s "$(awk -v ms="$unplugged_ms" 'BEGIN { print ms / 1000 + 1.0 }')"
echo "run_hid: PASS"
