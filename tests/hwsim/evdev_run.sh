#!/usr/bin/env bash
# evdev_run.sh TYPE[,TYPE...] (hwsim guest): `panolight run --input evdev:name=...` on a uinput
# device that plays a knob's kernel driver (hwsim_uinput_knob). Types given together share one boot (and one
# uinput load; tests/hwsim/scenarios_host.sh is the host side, one CTest test a type): each runs in
# $HWSIM_WORK/TYPE and leaves guest-status, guest.log and check-args. TYPE rotary, the rotary-encoder driver's
# REL_X, unplugged and plugged back as its REL_DIAL variant (linux,axis); or powermate, a Griffin
# PowerMate's REL_DIAL + BTN_0, unplugged and plugged back. The knob turns 1, 5, -2; then a second
# reader checks that the player holds the device grabbed (EVIOCGRAB: busy, and it sees nothing of
# one more step); the PowerMate clicks (axis -> elevation) and turns 3; unplug, 0.5 s, plug, turn 2.
# Each turn waits until the player's trace has held the value before it 0.4 s (hwsim_wait_trace_plateau).
# check_trace.py (on the host): the detents plateaus and axes, one disconnect shorter than the
# unplug + 1 s. Needs PANOLIGHT_BIN, HWSIM_UINPUT_KNOB.
set -euo pipefail
. "${HWSIM_LIB:?}"
types=${1:?rotary or powermate, or both: rotary,powermate}
app=${PANOLIGHT_BIN:?}
knob=${HWSIM_UINPUT_KNOB:?}
hwsim_modprobe uinput

run_type() { # TYPE, in work=$HWSIM_WORK/TYPE (hwsim_run_scenarios)
  type=$1
  trace="$work/evdev-$type-trace.jsonl"
  hwsim_write_config "$work/hwsim.toml"
  hwsim_write_scene "$work/scene.toml"
  case "$type" in
    rotary) first=rotary-rel-x second=rotary-dial name=rotary middle=() plateaus=0,1:az,6:az,4:az,5:az,7:az ;;
    powermate) first=powermate second=powermate name=PowerMate middle=(click wait 800 turn 3 wait-file "$work/at8")
               plateaus=0,1:az,6:az,4:az,5:az,8:el,10:el ;;
    *) hwsim_fail "evdev_run.sh: unknown type '$type'" ;;
  esac
  rm -f "$trace" "$work"/go "$work"/at* "$work/done"
  # Each plateau is held until the trace shows it for $hold s (hold_plateau): fixed waits of 800 ms
  # left the 4 under check_trace.py's 0.3 s once at load 13 (frames of 0.3-0.6 s under TCG).
  "$knob" --type "$first" plug wait-file "$work/go" turn 1 wait-file "$work/at1" turn 5 wait-file "$work/at6" \
    turn -2 wait-file "$work/at4" expect-grabbed wait-file "$work/at5" "${middle[@]}" unplug wait 500 \
    type "$second" plug turn 2 wait-file "$work/done" > "$work/knob.txt" 2>&1 &
  knob_pid=$!
  for i in $(seq 1 600); do grep -q "^plug: '" "$work/knob.txt" 2>/dev/null && break; sleep 0.05; done
  grep -q "^plug: '" "$work/knob.txt" || hwsim_fail "the uinput knob did not appear: $(tail -n 2 "$work/knob.txt")"
  "$app" run --config "$work/hwsim.toml" --scene "$work/scene.toml" --display headless --size 64x36 --clock real \
    --duration 240 --input "evdev:name=$name" --trace "$trace" > "$work/run.log" 2>&1 &
  pid=$!
  HWSIM_APP_PID=$pid HWSIM_APP_LOG="$work/run.log"
  trap 'touch "$work/done"; kill "$pid" "$knob_pid" 2>/dev/null || true' EXIT
  hwsim_wait_trace_frames "$trace" 240
  # check_trace.py counts a value held >= 0.3 s of trace time (--min-plateau-s); the knob turns on
  # once the trace has held the last one 0.4 s, so every plateau is one whatever the frame times.
  hold=0.4
  hwsim_wait_trace_plateau "$trace" 0 "$hold" 30
  touch "$work/go"
  pl=${plateaus#0,}
  for at in ${pl//,/ }; do
    at=${at%%:*}
    hwsim_wait_trace_plateau "$trace" "$at" "$hold" 40 # the first recompute runs cold code
    touch "$work/at$at"
  done
  hwsim_stop_app
  status=$hwsim_app_status
  trap - EXIT
  touch "$work/done"
  wait "$knob_pid" || hwsim_fail "hwsim_uinput_knob failed: $(tail -n 3 "$work/knob.txt")"
  [ "$status" = 0 ] || { tail -n 20 "$work/run.log"; hwsim_fail "panolight run exited $status"; }
  grep -q "expect-grabbed: EVIOCGRAB busy, a second reader saw 0 events" "$work/knob.txt" ||
    hwsim_fail "no grab check in $(cat "$work/knob.txt")"
  grep -q "input: evdev knob back on" "$work/run.log" || hwsim_fail "the player did not say the knob came back"
  hwsim_note "$(grep -E "evdev knob" "$work/run.log" | sed 's/^.*input: //' | tr '\n' ';')"
  hwsim_host_check "$trace" --plateaus "$plateaus" --disconnects 1 --max-disconnect-s 1.5
  echo "evdev_run $type: PASS (guest part)"
}

hwsim_run_scenarios run_type "$types"
