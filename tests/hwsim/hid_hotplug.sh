#!/usr/bin/env bash
# hid_hotplug.sh (hwsim guest; stand-in for the app): proves the uhid -> hid-generic -> hidraw
# -> hidapi path the app's hid backend uses. hwsim_uhid_knob plays a radial controller and a
# consumer-control volume knob (turns, clicks, unplug, re-plug); hwsim_hid_probe finds each by
# usage through hidapi's enumeration, reads every report, survives the unplug and must reopen
# the device within one second of its return. Needs HWSIM_UHID_KNOB and HWSIM_HID_PROBE.
set -euo pipefail
. "${HWSIM_LIB:?}"
knob=${HWSIM_UHID_KNOB:?}
probe=${HWSIM_HID_PROBE:?}
work=${HWSIM_WORK:-/tmp}

# field JSON KEY: the integer value of KEY in the probe's one-line JSON
field() { echo "$1" | sed -n "s/.*\"$2\": *\(-\{0,1\}[0-9]*\).*/\1/p"; }

check() { # TYPE: one knob type through plug, turns, click, unplug, re-plug, turns, click
  local type=$1 out summary
  "$probe" --type "$type" --duration-ms 60000 --poll-ms 100 > "$work/probe-$type.json" &
  local pid=$!
  "$knob" --type "$type" --detent-ms 10 plug turn 12 turn -5 click unplug wait 400 \
          plug turn 3 click wait 200 > "$work/knob-$type.txt" ||
    hwsim_fail "$type: hwsim_uhid_knob failed"
  sleep 0.3
  kill -TERM "$pid"
  wait "$pid" || hwsim_fail "$type: hwsim_hid_probe failed"
  out=$(cat "$work/probe-$type.json")
  summary="$type: $out"
  [ "$(field "$out" opens)" = 2 ] || hwsim_fail "$summary: expected 2 opens (plug, re-plug)"
  [ "$(field "$out" reconnects)" = 1 ] || hwsim_fail "$summary: expected 1 reconnect"
  [ "$(field "$out" detents)" = 10 ] || hwsim_fail "$summary: expected 12 - 5 + 3 = 10 detents"
  [ "$(field "$out" presses)" = 2 ] || hwsim_fail "$summary: expected 2 presses"
  [ "$(field "$out" releases)" = 2 ] || hwsim_fail "$summary: expected 2 releases"
  [ "$(field "$out" max_reopen_ms)" -le 1000 ] ||
    hwsim_fail "$summary: the re-plugged device was reopened after more than 1 s"
  hwsim_note "ok: $summary"
}

check radial
check consumer
echo "hid_hotplug: PASS"
