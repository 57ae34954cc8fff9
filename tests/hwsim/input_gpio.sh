#!/usr/bin/env bash
# input_gpio.sh (hwsim guest): panolight's own gpio backend (pl_input, libgpiod v1, or v2 in hwsim.v2.*) against
# a gpio-sim encoder. hwsim_input_events runs the backend while hwsim_gpio_driver turns the
# knob; after every phase the decoded detents must equal what was turned (so the direction is
# right and no step is lost or invented), with clean edges and with contact bounce, and every
# click must give exactly one press and one release. (A bouncing button: button_bounce.sh.) Needs HWSIM_INPUT_EVENTS, HWSIM_GPIO_DRIVER.
set -euo pipefail
. "${HWSIM_LIB:?}"
drv=${HWSIM_GPIO_DRIVER:?}
reader=${HWSIM_INPUT_EVENTS:?}
work=${HWSIM_WORK:-/tmp}
label=panolight-sim

hwsim_gpio_sim_create "$label" ENC_A ENC_B ENC_SW
"$drv" --label "$label" rest > /dev/null # rest state 11, button released (active low)

events="$work/input-gpio-events.jsonl"
"$reader" --input "gpio:chip=$label,a=ENC_A,b=ENC_B,sw=ENC_SW" --events --duration-ms 90000 \
  > "$events" 2> "$work/input-gpio-reader.log" &
pid=$!
# (a file, not a pipe through tee: the guest has no /dev/fd for process substitution)
trap 'kill "$pid" 2>/dev/null || true; cat "$work/input-gpio-reader.log" >&2' EXIT
hwsim_wait_line_used "$label" ENC_A 20
hwsim_expect_gpiod_api "$work/input-gpio-reader.log"

sum_detents() { sed -n 's/.*"type":"rotate","detents":\(-\{0,1\}[0-9]*\).*/\1/p' "$events" |
                  awk '{ s += $1 } END { print s + 0 }'; }
count_type() { grep -c "\"type\":\"$1\"" "$events" || true; }

expect() { # DETENTS PRESSES WHAT: wait up to 3 s for the backend to catch up, then compare
  local i got
  for i in $(seq 1 60); do
    got=$(sum_detents)
    [ "$got" = "$1" ] && [ "$(count_type press)" = "$2" ] && [ "$(count_type release)" = "$2" ] && break
    sleep 0.05
  done
  [ "$got" = "$1" ] || hwsim_fail "$3: the gpio backend decoded $got detents, expected $1"
  [ "$(count_type press)" = "$2" ] && [ "$(count_type release)" = "$2" ] ||
    hwsim_fail "$3: $(count_type press) presses / $(count_type release) releases, expected $2 each"
  hwsim_note "ok: $3 (detents $got, presses $2)"
}

"$drv" --label "$label" --edge-us 80 turn 10 > /dev/null
expect 10 0 "10 detents clockwise"
"$drv" --label "$label" --edge-us 80 turn -7 > /dev/null
expect 3 0 "7 detents counter-clockwise"
"$drv" --label "$label" --edge-us 80 click > /dev/null
expect 3 1 "a click"
"$drv" --label "$label" --edge-us 60 --bounce 3 --seed 7 --detent-ms 10 turn 24 turn -30 > /dev/null
expect -3 1 "24 + 30 detents with contact bounce"
"$drv" --label "$label" --edge-us 80 press wait 300 release > /dev/null
expect -3 2 "a press held 0.3 s"

kill -TERM "$pid"
wait "$pid" || hwsim_fail "hwsim_input_events failed"
summary=$(tail -n 1 "$events")
echo "$summary" | grep -q '"invalid_transitions":0,' || hwsim_fail "invalid transitions: $summary"
echo "$summary" | grep -q '"lost_events":0,' || hwsim_fail "kernel event queue overflowed: $summary"
echo "$summary" | grep -q '"detents":-3,' || hwsim_fail "final count: $summary"
echo "input_gpio: PASS $summary"
