#!/usr/bin/env bash
# kms.sh SCENARIO[,SCENARIO...] DRIVER (hwsim guest, booted by kms_host.sh with a display device):
# `panolight run --display kms` against the kernel's own DRM driver (bochs or virtio-gpu), Mesa's
# kms_swrast drawing through GBM. Several scenarios share one boot (and one module load): each runs
# in its own folder $HWSIM_WORK/SCENARIO (guest-lib.sh: hwsim_run_scenarios) and leaves its verdict,
# its log, the arguments of its trace check (check-args) and, for a screendump, the player
# arguments of the host's reference frame (reference-args); the host (scenarios_host.sh) checks the
# rest afterwards, where Python costs a fraction of what it costs under TCG. A scenario name ending
# in "-legacy" runs with PANOLIGHT_KMS_LEGACY=1 (drmModeSetCrtc, drmModePageFlip). What each asserts
# (docs/hwsim.md):
#   screen   the frame on screen: the player is stopped (SIGSTOP) once the trace shows frame 4,
#            the host takes a QMP screendump (compared on the host with the headless frame), then
#            it resumes; SIGTERM; exit 0 and the console's CRTC state as before
#   fail     as screen, but presenting fails after 12 frames (PANOLIGHT_KMS_FAIL_AFTER): exit 1
#            with the error named, and the console restored by the player's error path
#   master   a second player on the same device: "DRM master is held", the first keeps
#            presenting; then the first is killed (SIGKILL): the kernel restores the console
#   badmode  a mode the connector lacks, then a connector that does not exist: a clear error,
#            exit 1, the console untouched
#   pacing, unpaced, hd, enomem: one player run to its end (--frames), one row each in frames_table:
#   pacing   the configured connector and mode: exit 0, the console restored; present_t rises, one
#            flip in flight, no EBUSY, the interval follows the mode's refresh
#   unpaced  as pacing, with --clock unpaced (a frame whenever the display takes one): bochs has no
#            vblank interrupt and completes each flip at once, so the frames follow each other at
#            the render's pace, each begun right after the previous flip's event, not a refresh apart
#   hd       drm_mode 1920x1080 (the device needs vgamem for two such buffers, kms_host.sh): it
#            modesets, flips and exits 0, the console restored
#   enomem   a second device, bochs with its default 16 MB of vgamem (HWSIM_KMS_EXTRA_DEVICE),
#            loaded now as /dev/dri/card1; drm_mode 1920x1080 on it: the modeset works, the
#            first flip gets ENOMEM: exit 1, one line naming the mode and the memory
# For every player that presented: the log says which modesetting ran and that there is no udev
# monitor (the guest has no udevd), and the flips' exit figures show no EBUSY.
# Needs PANOLIGHT_BIN, HWSIM_KMS_PROBE; PANOLIGHT_KMS_LEGACY passes through.
set -euo pipefail
. "${HWSIM_LIB:?}"
scenarios=${1:?scenario}
driver=${2:?driver}
app=${PANOLIGHT_BIN:?}
probe=${HWSIM_KMS_PROBE:?}
top=${HWSIM_WORK:-/tmp}
work=$top
[ -x "$app" ] || hwsim_fail "no panolight binary at $app"
hwsim_note "job started"

t0=$(date +%s.%N)
hwsim_drm_load "$driver"
hwsim_note "$driver loaded in $(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s"
# bochs has no Mesa driver of its own: without this the loader first fails on bochs-drm.
export MESA_LOADER_DRIVER_OVERRIDE=kms_swrast
crtc_state() { "$probe" state | grep '^crtc' | tr '\n' ' '; }
"$probe" state > "$work/state-console.txt"
console=$(crtc_state)
hwsim_note "console: $console; $(grep '^connector' "$work/state-console.txt" | cut -c1-160)"
case "$console" in *"fb=0 "*|*mode=none*) hwsim_fail "no console on the CRTC before the player ran: $console" ;; esac
hwsim_write_scene "$top/scene.toml"
connector=Virtual-1

start_player() { # NAME EXTRA...: in the background; sets pid, trace, log
  local name=$1; shift
  trace="$work/$name-trace.jsonl" log="$work/$name.log"
  rm -f "$trace"
  "$app" "${player_args[@]}" --trace "$trace" "$@" > "$log" 2>&1 &
  pid=$!
  HWSIM_APP_PID=$pid HWSIM_APP_LOG=$log
}

wait_player() { # WANT WHAT: the background player exits with status WANT
  local status=0
  HWSIM_APP_PID=
  wait "$pid" || status=$?
  pid=
  [ "$status" = "$1" ] || { tail -n 20 "$log" >&2; hwsim_fail "panolight run $2: exit $status, expected $1"; }
}

expect_log() { # LOG PATTERN WHAT
  grep -Eq "$2" "$1" || { tail -n 20 "$1" >&2; hwsim_fail "$1: no line matching '$2' ($3)"; }
}

check_player_log() { # LOG: the lines every player that presented must have written
  expect_log "$1" "kms: $connector, [0-9]+x[0-9]+@[0-9.]+, CRTC [0-9]+, $method" "$method modesetting"
  expect_log "$1" "kms: no udev monitor \(udevd is not running" "the no-udev notice"
  expect_log "$1" "hotplug by re-probing" "the timer re-probe"
  if grep -q "hotplug by udev" "$1"; then hwsim_fail "$1 claims hotplug by udev, the guest has no udevd"; fi
  expect_log "$1" "kms: [0-9]+ flips, 0 frames dropped \(0 EBUSY\)" "no dropped flip, no EBUSY"
  hwsim_note "$(grep -Eo 'kms: [0-9]+ flips.*' "$1")"
}

holder_start() { # the device stays open, so that only the player's own restore can restore
  rm -f "$work/release"
  "$probe" hold "$work/release" > "$work/holder.txt" 2>&1 &
  holder=$!
  for i in $(seq 1 50); do grep -q holding "$work/holder.txt" 2>/dev/null && return 0; sleep 0.1; done
  hwsim_fail "hwsim_kms_probe hold did not start: $(cat "$work/holder.txt")"
}
holder_stop() { touch "$work/release"; wait "$holder" || hwsim_fail "hwsim_kms_probe hold failed"; }

expect_console() { # WHEN
  local now
  now=$(crtc_state)
  [ "$now" = "$console" ] || hwsim_fail "console not restored $1: CRTC now '$now', before '$console'"
  hwsim_note "ok: console restored $1 ($now)"
}

display_config() { # KEY=VALUE...: a [display] section appended to the scenario's config
  local kv
  printf '[display]\n' >> "$work/hwsim.toml"
  for kv in "$@"; do printf '%s = "%s"\n' "${kv%%=*}" "${kv#*=}" >> "$work/hwsim.toml"; done
}

screen_scenario() { # screen or fail: a screendump of the stopped player, then SIGTERM or the failure
  holder_start
  if [ "$scenario" = fail ]; then export PANOLIGHT_KMS_FAIL_AFTER=12; fi
  start_player player --duration 200
  hwsim_wait_trace_count "$trace" 5 120
  kill -STOP "$pid"
  shown=$(hwsim_trace_frames "$trace")
  during=$(crtc_state)
  [ "$during" != "$console" ] || hwsim_fail "the CRTC still shows the console while the player runs"
  hwsim_screendump "$work/screen.png"
  kill -CONT "$pid"
  hwsim_note "screendump with the player stopped after $shown frames; CRTC then: $during"
  # The host renders the same frame headless: this config, scene and view, the mode's size.
  size=$(grep -Eo "kms: $connector, [0-9]+x[0-9]+" "$log" | sed 's/.*, //')
  printf '%s\n' --config "$work/hwsim.toml" --scene "$top/scene.toml" --size "$size" --yaw 30 --pitch -10 \
    > "$work/reference-args"
  if [ "$scenario" = screen ]; then
    hwsim_wait_trace_count "$trace" $((shown + 3)) 60
    kill -TERM "$pid"
    wait_player 0 "after SIGTERM"
    expect_log "$log" "signal 15: stopping" "the SIGTERM stop"
    when="after SIGTERM"
  else
    for i in $(seq 1 600); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    wait_player 1 "(failure)"
    expect_log "$log" "present: kms: present failed on purpose after 12 frames" "the failure named"
    when="after a failure (exit 1)"
  fi
  check_player_log "$log"
  expect_console "$when"
  holder_stop
  hwsim_host_check "$trace" --present --min-frames 8
}

badmode_scenario() { # a mode the connector lacks, then a connector that does not exist
  local row name mode conn want what status
  # log | mode | connector | the error line | what it shows
  for row in "badmode|1234x567|$connector|kms: /dev/dri/card0: $connector: .*1234x567|the refused mode" \
             "badconn||HDMI-A-9|connector HDMI-A-9 does not exist|the refused connector"; do
    IFS='|' read -r name mode conn want what <<< "$row"
    hwsim_write_config "$work/hwsim.toml"
    display_config "drm_connector=$conn" "drm_mode=$mode"
    status=0
    "$app" "${player_args[@]}" --frames 1 > "$work/$name.log" 2>&1 || status=$?
    [ "$status" != 0 ] || hwsim_fail "$what: exit 0"
    expect_log "$work/$name.log" "$want" "the error names it ($what)"
    [ "$(grep -c . "$work/$name.log")" -lt 30 ] || hwsim_fail "$what: a long log for one error"
    hwsim_note "ok: exit $status, $(grep -E "$want" "$work/$name.log" | tail -n 1)"
    expect_console "after $what"
  done
}

master_scenario() { # a second player on the same device, then SIGKILL to the first
  start_player first --duration 200
  hwsim_wait_trace_count "$trace" 3 120
  status=0
  "$app" "${player_args[@]}" --frames 1 > "$work/second.log" 2>&1 || status=$?
  [ "$status" != 0 ] || hwsim_fail "the second player on the same device exited 0"
  expect_log "$work/second.log" "cannot become DRM master on /dev/dri/card0 .*DRM master is held by another program" \
    "a clear error"
  hwsim_note "ok: second player exit $status: $(grep -o 'cannot become DRM master.*' "$work/second.log")"
  n=$(hwsim_trace_frames "$trace")
  hwsim_wait_trace_count "$trace" $((n + 5)) 60
  hwsim_note "ok: the first player went on presenting ($n -> $(hwsim_trace_frames "$trace") frames)"
  HWSIM_APP_PID=
  kill -KILL "$pid"
  wait "$pid" 2>/dev/null || true
  pid=
  sleep 0.5
  expect_console "by the kernel after the player was killed (SIGKILL)"
  hwsim_host_check "$trace" --present --min-frames 8
}

# The scenarios that run one player to its end with --frames. One row each:
#   scenario | [display] keys | frames | exit | the log line that must be there (the modeset) |
#   the console after it (a WHEN for expect_console, or - where the player ran on another card) |
#   the trace check's extra arguments
frames_table() {
  local mode=${HWSIM_KMS_MODE:-320x240} n=${HWSIM_KMS_FRAMES:-12}
  cat <<EOF
pacing|drm_connector=$connector drm_mode=$mode|$n|0|kms: $connector, $mode@|after a normal exit|--present --refresh-hz @REFRESH@ --min-frames $n
unpaced|drm_connector=$connector drm_mode=$mode|$n|0|kms: $connector, $mode@|after a normal exit (unpaced)|--present --unpaced-hz @REFRESH@ --min-frames $n
hd|drm_connector=$connector drm_mode=1920x1080|3|0|kms: $connector, 1920x1080@|after a normal exit at 1920x1080|--present --min-frames 3
enomem|drm_device=/dev/dri/card1 drm_mode=1920x1080|3|1|kms: Virtual-[0-9]+, 1920x1080@[0-9.]+, CRTC [0-9]+, atomic|-|
EOF
}

frames_scenario() { # SCENARIO: its row of frames_table
  local row keys frames want mode_re when check refresh
  row=$(frames_table | grep "^$1|") || hwsim_fail "kms.sh: unknown scenario '$1'"
  IFS='|' read -r _ keys frames want mode_re when check <<< "$row"
  # shellcheck disable=SC2086 # the keys are words
  display_config $keys
  if [ "$1" = enomem ]; then enomem_device; fi
  [ "$when" = - ] || holder_start
  start_player player --frames "$frames"
  wait_player "$want" "($1)"
  expect_log "$log" "$mode_re" "the configured connector and mode"
  if [ "$want" = 0 ]; then check_player_log "$log"; fi
  if [ "$when" != - ]; then expect_console "$when"; holder_stop; fi
  if [ "$1" = enomem ]; then enomem_checks; fi
  [ -z "$check" ] && return 0
  refresh=$(grep -Eo "kms: $connector, [0-9]+x[0-9]+@[0-9.]+" "$log" | sed 's/.*@//')
  # shellcheck disable=SC2086 # the check's arguments are words
  hwsim_host_check "$trace" ${check//@REFRESH@/$refresh}
}

enomem_device() { # the second device, bochs with its default vgamem, as /dev/dri/card1
  hwsim_modprobe drm_ttm_helper ttm drm_vram_helper bochs
  for i in $(seq 1 100); do [ -e /dev/dri/card1 ] && break; sleep 0.05; done
  [ -e /dev/dri/card1 ] || hwsim_fail "bochs loaded but no /dev/dri/card1 (run with HWSIM_KMS_EXTRA_DEVICE)"
  hwsim_note "card1 (bochs, default vgamem) before the player: $(card1)"
}
card1() { "$probe" --device /dev/dri/card1 state | grep '^crtc' | tr '\n' ' '; }
enomem_checks() { # No drm_connector: the kernel numbers connector names across devices (Virtual-2).
  expect_log "$log" "Virtual-[0-9]+: the first page flip failed: out of video memory \(ENOMEM\) at 1920x1080: two buffers of it take 2 x 7.9 MiB = 15.8 MiB .*drm_mode" \
    "one line naming the mode and the memory"
  [ "$(grep -c . "$log")" -lt 30 ] || hwsim_fail "enomem: a long log for one error"
  hwsim_note "ok: exit 1: $(grep -o 'the first page flip failed.*' "$log" | head -n 1)"
  # card1's CRTC is not compared: fbcon is on card0, card1's CRTC was off before, and on the last
  # close the kernel's fbdev emulation sets its own mode there (seen: fb=37 320x240@75).
  hwsim_note "card1 after the player: $(card1)"
}

run_scenario() { # SCENARIO (in a subshell, work=$HWSIM_WORK/SCENARIO: hwsim_fail ends only it)
  scenario=${1%-legacy}
  method=atomic
  if [ "$scenario" != "$1" ]; then export PANOLIGHT_KMS_LEGACY=1; fi
  [ "${PANOLIGHT_KMS_LEGACY:-}" = 1 ] && method=legacy
  hwsim_write_config "$work/hwsim.toml"
  # The view and light the host's reference frame uses too: a static picture.
  local clock=real
  [ "$scenario" = unpaced ] && clock=unpaced
  player_args=(run --config "$work/hwsim.toml" --scene "$top/scene.toml" --display kms --input none
               --clock "$clock" --yaw 30 --pitch -10)
  trap 'touch "$work/release"; [ -n "${pid:-}" ] && kill -KILL "$pid" 2>/dev/null; true' EXIT
  case "$scenario" in
    screen|fail) screen_scenario ;;
    badmode) badmode_scenario ;;
    master) master_scenario ;;
    *) frames_scenario "$scenario" ;;
  esac
  trap - EXIT
  echo "kms $1 ($driver, $method): PASS (guest part)"
}

hwsim_run_scenarios run_scenario "$scenarios"
echo "kms $scenarios ($driver): PASS (guest part)"
