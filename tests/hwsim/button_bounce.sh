#!/usr/bin/env bash
# button_bounce.sh (hwsim guest): the gpio backend's button debounce against a bouncing contact.
# Each click is a press held 100 ms and a release, both with contact bounce (extra toggle pairs
# 80 or 300 us apart by the driver's schedule); the backend must give exactly one press and one
# release per click, with the loop idle and with it busy 30 ms a frame (--busy-ms, as the player
# is while it renders).
# This used to fail (docs/hwsim.md): a bouncing release whose last edge gpio-sim dropped came out
# as release, press, release (an extra click, which switches the knob's axis back), until the
# backend read the SW line when the debounce window ends and the window ran until the line was
# quiet. Under TCG on a loaded host one click's bounce stretches to 5-8 ms of guest time (QEMU
# descheduled between two pull writes), so the backend debounces 20 ms here (debounce_us; a
# click is held 100 ms); the 5 ms default is for real contacts. By hand:
#   scripts/hwsim/run-guest.sh tests/hwsim/button_bounce.sh   (HWSIM_* as in CMakeLists.txt)
set -euo pipefail
. "${HWSIM_LIB:?}"
drv=${HWSIM_GPIO_DRIVER:?}
reader=${HWSIM_INPUT_EVENTS:?}
work=${HWSIM_WORK:-/tmp}
label=panolight-sim

hwsim_gpio_sim_create "$label" ENC_A ENC_B ENC_SW
"$drv" --label "$label" rest > /dev/null
debounce_us=${HWSIM_DEBOUNCE_US:-20000}
# A phase whose bounce the driver could not deliver with gaps well inside the debounce window
# (guest time; the window runs until the line is quiet that long) says nothing about the
# debouncer: it is run again, up to 3 times, and the lane fails if it never could be delivered
# (the host is too loaded for this test).
stretch_limit_us=$((debounce_us * 3 / 4))
failures=0
for busy in 0 30; do
  for attempt in 1 2 3; do
    events="$work/button-bounce-$busy-$attempt.jsonl"
    reader_log="$work/button-bounce-$busy-$attempt-reader.log"
    "$reader" --input "gpio:chip=$label,a=ENC_A,b=ENC_B,sw=ENC_SW,debounce_us=$debounce_us" --events \
      --busy-ms "$busy" --duration-ms 60000 > "$events" 2> "$reader_log" &
    pid=$!
    hwsim_wait_line_used "$label" ENC_SW 20
    hwsim_expect_gpiod_api "$reader_log"
    clicks=0
    stretched=0
    for spec in "80 2 9" "80 3 10" "300 2 11" "300 3 12"; do
      read -r edge bounce seed <<< "$spec"
      out=$("$drv" --label "$label" --edge-us "$edge" --bounce "$bounce" --seed "$seed" \
        press wait 100 release)
      gap=$(echo "$out" | sed -n 's/.*max_bounce_gap_us=\([0-9]*\).*/\1/p')
      [ "${gap:-0}" -lt "$stretch_limit_us" ] || stretched=$((stretched + 1))
      clicks=$((clicks + 1))
      sleep 0.3
    done
    kill -TERM "$pid"
    status=0
    wait "$pid" || status=$?
    cat "$reader_log" >&2
    lost_sw=$(grep -c 'an edge was lost below us' "$reader_log" || true)
    [ "$status" = 0 ] || hwsim_fail "hwsim_input_events failed"
    [ "$stretched" = 0 ] && break
    hwsim_note "busy $busy ms, attempt $attempt: $stretched of $clicks clicks' bounce had a gap >= $stretch_limit_us us of guest time (QEMU descheduled); again"
  done
  [ "$stretched" = 0 ] || hwsim_fail "busy $busy ms: the driver could not deliver a bounce inside the debounce window in 3 attempts (host overloaded)"
  summary=$(tail -n 1 "$events")
  if echo "$summary" | grep -q "\"presses\":$clicks,\"releases\":$clicks,"; then
    hwsim_note "ok: busy $busy ms: $clicks bouncing clicks, $clicks presses (attempt $attempt; the SW read corrected a lost edge $lost_sw times)"
  else
    hwsim_note "busy $busy ms: $clicks bouncing clicks gave $summary"
    failures=$((failures + 1))
  fi
done

# Lost edges for real: the reader sleeps 600 ms after each wake-up (a stalled frame) while one
# press bounces 12 times (25 edges). libgpiod v1's kernel queue keeps 16 events per line and
# drops the rest, so the last edge the backend sees (the 16th) says "released" while the line is
# pressed: only the read at the window's end gets it right. (v2: a 1024-event buffer and the
# kernel's own debounce; nothing is lost, the click must still be one.)
# The same guard as above: a press whose 25 edges the driver could not write with gaps inside the
# debounce window (QEMU descheduled) is a second press to any debouncer; the likely cause of the 3
# presses for 2 clicks seen once at load 12 beside another GPIO guest (this phase had no such
# guard; not reproduced). Such a run is run again.
for attempt in 1 2 3; do
  events="$work/button-bounce-stall.jsonl"
  "$reader" --input "gpio:chip=$label,a=ENC_A,b=ENC_B,sw=ENC_SW,debounce_us=$debounce_us" --events \
    --busy-ms 600 --duration-ms 60000 > "$events" 2> "$work/button-bounce-stall-reader.log" &
  pid=$!
  hwsim_wait_line_used "$label" ENC_SW 20
  sleep 1
  stretched=0
  for k in 1 2; do
    out=$("$drv" --label "$label" --edge-us 80 --bounce-exact 12 press wait 1500 release)
    gap=$(echo "$out" | sed -n 's/.*max_bounce_gap_us=\([0-9]*\).*/\1/p')
    [ "${gap:-0}" -lt "$stretch_limit_us" ] || stretched=$((stretched + 1))
    sleep 1.5
  done
  kill -TERM "$pid"
  status=0
  wait "$pid" || status=$?
  cat "$work/button-bounce-stall-reader.log" >&2
  [ "$status" = 0 ] || hwsim_fail "hwsim_input_events failed"
  [ "$stretched" = 0 ] && break
  hwsim_note "stalled 600 ms, attempt $attempt: $stretched of 2 clicks' bounce had a gap >= $stretch_limit_us us of guest time (QEMU descheduled); again"
done
[ "$stretched" = 0 ] || hwsim_fail "stalled 600 ms: the driver could not deliver a bounce inside the debounce window in 3 attempts (host overloaded)"
lost_sw=$(grep -c 'an edge was lost below us' "$work/button-bounce-stall-reader.log" || true)
summary=$(tail -n 1 "$events")
if echo "$summary" | grep -q '"presses":2,"releases":2,'; then
  hwsim_note "ok: stalled 600 ms: 2 clicks of 25 edges each, 2 presses (the SW read corrected a lost edge $lost_sw times)"
else
  hwsim_note "stalled 600 ms: 2 clicks of 25 edges each gave $summary (SW read corrections: $lost_sw)"
  failures=$((failures + 1))
fi

[ "$failures" = 0 ] || hwsim_fail "bouncing clicks were not debounced to one press each"
echo "button_bounce: PASS"
