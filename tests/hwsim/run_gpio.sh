#!/usr/bin/env bash
# run_gpio.sh (hwsim guest): `panolight run` with its gpio backend on a gpio-sim encoder, real
# clock, headless display, while hwsim_gpio_driver turns the knob in phases: 1 + 9 clockwise, 7
# back, 24 with contact bounce, 30 back with bounce, a click (the axis switches to elevation),
# 5 clockwise. check_trace.py then asserts on the trace: the detents plateaus exactly as turned,
# monotonic in between, the sun moving on the right axis by 2 degrees a detent.
# Needs PANOLIGHT_BIN, HWSIM_GPIO_DRIVER, HWSIM_CHECK_TRACE.
set -euo pipefail
. "${HWSIM_LIB:?}"
app=${PANOLIGHT_BIN:?}
drv=${HWSIM_GPIO_DRIVER:?}
check=${HWSIM_CHECK_TRACE:?}
work=${HWSIM_WORK:-/tmp}
[ -x "$app" ] || hwsim_fail "no panolight binary at $app (build the panolight target)"
label=panolight-sim
trace="$work/run-gpio-trace.jsonl"

hwsim_gpio_sim_create "$label" ENC_A ENC_B ENC_SW
"$drv" --label "$label" rest > /dev/null
hwsim_write_config "$work/hwsim.toml"
hwsim_write_scene "$work/scene.toml"
rm -f "$trace"
"$app" run --config "$work/hwsim.toml" --scene "$work/scene.toml" --display headless --size 64x36 --clock real --duration 240 \
  --input "gpio:chip=$label,a=ENC_A,b=ENC_B,sw=ENC_SW" --trace "$trace" \
  > "$work/run-gpio.log" 2>&1 &
pid=$!
HWSIM_APP_PID=$pid HWSIM_APP_LOG="$work/run-gpio.log"
trap 'kill "$pid" 2>/dev/null || true' EXIT
hwsim_wait_trace_frames "$trace" 240
hwsim_wait_warm_up "$work/run-gpio.log" 240
hwsim_wait_line_used "$label" ENC_A 10
hwsim_expect_gpiod_api "$work/run-gpio.log"
sleep 0.5 # the first plateau: 0

phase() { # DETENTS_AFTER DRIVER_ARGS...
  local want=$1; shift
  "$drv" --label "$label" --edge-us 80 "$@" > /dev/null || hwsim_fail "hwsim_gpio_driver $* failed"
  hwsim_wait_trace_detents "$trace" "$want" 15
  sleep 0.6 # a plateau the checker can see, with the sun eased to its target
}
# One detent first: the player's first recompute runs cold code, which TCG translates slowly
# (~0.3 s); a loop stalled that long lets v1's 16-event kernel queue overflow mid-turn. Then
# 30 ms a detent (a brisk hand), and 60 ms with bounce (up to 20 edges a detent).
phase 1 turn 1
phase 10 --detent-ms 30 turn 9
phase 3 --detent-ms 30 turn -7
phase 27 --edge-us 60 --bounce 2 --seed 7 --detent-ms 60 turn 24
phase -3 --edge-us 60 --bounce 2 --seed 8 --detent-ms 60 turn -30
"$drv" --label "$label" press wait 100 release > /dev/null # clean: see button_bounce.sh
sleep 0.3
phase 2 --detent-ms 30 turn 5
hwsim_stop_app
status=$hwsim_app_status
trap - EXIT
[ "$status" = 0 ] || { tail -n 20 "$work/run-gpio.log"; hwsim_fail "panolight run exited $status"; }
hwsim_python "$check" "$trace" --plateaus 0,1:az,10:az,3:az,27:az,-3:az,2:el --disconnects 0
echo "run_gpio: PASS"
