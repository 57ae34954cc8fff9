#!/usr/bin/env bash
# input_hid.sh (hwsim guest): panolight's own hid backend (pl_input over hidapi/hidraw) against
# uhid knobs: a radial controller in Windows' units (tenths of a degree, 100 per detent, which
# the backend must infer from the descriptor) and a consumer-control volume knob. Each knob
# turns, clicks, is unplugged and re-plugged, and turns again: the detents and presses must
# all arrive, the loss must be reported, and the backend must reopen the knob within one second
# of its return. Needs HWSIM_INPUT_EVENTS and HWSIM_UHID_KNOB.
set -euo pipefail
. "${HWSIM_LIB:?}"
knob=${HWSIM_UHID_KNOB:?}
reader=${HWSIM_INPUT_EVENTS:?}
work=${HWSIM_WORK:-/tmp}

json_int() { echo "$1" | sed -n "s/.*\"$2\":\(-\{0,1\}[0-9]*\).*/\1/p"; }

check() { # TYPE SPEC KNOB_OPTIONS...
  local type=$1 spec=$2; shift 2
  local events="$work/input-hid-$type.jsonl" plugs="$work/knob-$type.txt" i
  "$knob" --type "$type" --detent-ms 10 "$@" plug turn 12 turn -5 click unplug wait 400 \
          plug turn 3 click wait 200 > "$plugs" &
  local knob_pid=$!
  for i in $(seq 1 100); do ls /sys/class/hidraw/ 2>/dev/null | grep -q hidraw && break; sleep 0.05; done
  "$reader" --input "$spec" --events --duration-ms 60000 > "$events" &
  local pid=$!
  wait "$knob_pid" || { kill "$pid"; hwsim_fail "$type: hwsim_uhid_knob failed"; }
  sleep 0.3
  kill -TERM "$pid"
  wait "$pid" || hwsim_fail "$type: hwsim_input_events --input $spec failed"
  local summary
  summary=$(tail -n 1 "$events")
  [ "$(json_int "$summary" detents)" = 10 ] || hwsim_fail "$type: expected 12 - 5 + 3 = 10 detents: $summary"
  [ "$(json_int "$summary" presses)" = 2 ] || hwsim_fail "$type: expected 2 presses: $summary"
  [ "$(json_int "$summary" releases)" = 2 ] || hwsim_fail "$type: expected 2 releases: $summary"
  [ "$(json_int "$summary" lost)" -ge 1 ] || hwsim_fail "$type: the unplug was not reported: $summary"
  [ "$(json_int "$summary" reconnects)" -ge 1 ] || hwsim_fail "$type: no reconnect counted: $summary"
  # Recovery: from the second plug to the backend's `connected` event after the loss.
  local replug connected
  replug=$(sed -n 's/^plug t_ns=\([0-9]*\)$/\1/p' "$plugs" | sed -n 2p)
  connected=$(awk -v after="$replug" -F'[:,]' '/"type":"connected"/ { if ($2 + 0 >= after + 0) { print $2; exit } }' "$events")
  [ -n "$replug" ] && [ -n "$connected" ] || hwsim_fail "$type: no connected event after the re-plug"
  local ms
  ms=$(( (connected - replug) / 1000000 ))
  [ "$ms" -le 1000 ] || hwsim_fail "$type: reopened $ms ms after the re-plug (limit 1000)"
  hwsim_note "ok: $type: reopened $ms ms after the re-plug; $summary"
}

check radial "hid:usage=radial" --per-detent 100
check consumer "hid:usage=consumer"
echo "input_hid: PASS"
