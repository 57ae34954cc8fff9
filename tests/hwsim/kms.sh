#!/usr/bin/env bash
# kms.sh SCENARIO[,SCENARIO...] DRIVER (hwsim guest, booted by kms_host.sh with a display device):
# `panolight run --display kms` against the kernel's own DRM driver (bochs or virtio-gpu), Mesa's
# kms_swrast drawing through GBM. Several scenarios share one boot (and one module load): each runs
# in its own folder $HWSIM_WORK/SCENARIO and writes its verdict to SCENARIO/guest-status (0 = pass)
# and its log to SCENARIO/guest.log; a failed scenario does not stop the next. The trace checks
# (check_trace.py) run on the host afterwards (kms_host.sh; Python under TCG costs seconds): each
# scenario leaves their arguments in SCENARIO/check-args. kms.sh exits 1 when any scenario failed.
# A scenario name ending in "-legacy" runs with PANOLIGHT_KMS_LEGACY=1 (drmModeSetCrtc,
# drmModePageFlip). What each scenario asserts (docs/hwsim.md):
#   screen   the frame on screen: the player is stopped (SIGSTOP) once the trace shows frame 4,
#            the host takes a QMP screendump (kms_host.sh compares it with the headless frame),
#            then it resumes; SIGTERM; exit 0 and the console's CRTC state as before
#   fail     as screen, but presenting fails after 12 frames (PANOLIGHT_KMS_FAIL_AFTER): exit 1
#            with the error named, and the console restored by the player's error path
#   pacing   the configured connector and mode, --frames: exit 0, the console restored; present_t
#            rises, one flip in flight, no EBUSY, the interval follows the mode's refresh
#   badmode  a mode the connector lacks, then a connector that does not exist: a clear error,
#            exit 1, the console untouched
#   master   a second player on the same device: "DRM master is held", the first keeps
#            presenting; then the first is killed (SIGKILL): the kernel restores the console
#   hd       drm_mode 1920x1080 (the device needs vgamem for two such buffers, kms_host.sh): it
#            modesets, flips and exits 0, the console restored
#   enomem   a second device, bochs with its default 16 MB of vgamem (HWSIM_KMS_EXTRA_DEVICE),
#            loaded now as /dev/dri/card1; drm_mode 1920x1080 on it: the modeset works, the
#            first flip gets ENOMEM: exit 1, one line naming the mode and the memory
# For every player that ran: the log says which modesetting ran and that there is no udev
# monitor (the guest has no udevd), and the flips' exit figures show no EBUSY.
# Needs PANOLIGHT_BIN, HWSIM_KMS_PROBE, HWSIM_CHECK_TRACE; PANOLIGHT_KMS_LEGACY passes through.
set -euo pipefail
. "${HWSIM_LIB:?}"
scenarios=${1:?scenario}
driver=${2:?driver}
app=${PANOLIGHT_BIN:?}
probe=${HWSIM_KMS_PROBE:?}
top=${HWSIM_WORK:-/tmp}
work=$top
[ -x "$app" ] || hwsim_fail "no panolight binary at $app"
uptime_s() { cut -d' ' -f1 /proc/uptime; }
hwsim_note "job started at guest uptime $(uptime_s) s"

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
# The view and light the host's reference frame uses too (kms_host.sh): a static picture.
player_args=() # set per scenario (its own config file)

start_player() { # NAME EXTRA...: in the background; sets pid, trace, log
  local name=$1; shift
  trace="$work/$name-trace.jsonl" log="$work/$name.log"
  rm -f "$trace"
  "$app" "${player_args[@]}" --trace "$trace" "$@" > "$log" 2>&1 &
  pid=$!
  HWSIM_APP_PID=$pid HWSIM_APP_LOG=$log
}

expect_log() { # LOG PATTERN WHAT
  grep -Eq "$2" "$1" || { tail -n 20 "$1" >&2; hwsim_fail "$1: no line matching '$2' ($3)"; }
}

check_player_log() { # LOG: the lines every player that presented must have written
  expect_log "$1" "kms: Virtual-1, [0-9]+x[0-9]+@[0-9.]+, CRTC [0-9]+, $method" "$method modesetting"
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

host_check() { # ARGS...: check_trace.py's arguments, run on the host by kms_host.sh
  printf '%s\n' "$@" > "$work/check-args"
}

run_scenario() { # SCENARIO (in a subshell: hwsim_fail exits it)
scenario=${1%-legacy}
method=atomic
if [ "$scenario" != "$1" ]; then export PANOLIGHT_KMS_LEGACY=1; fi
[ "${PANOLIGHT_KMS_LEGACY:-}" = 1 ] && method=legacy
hwsim_write_config "$work/hwsim.toml"
if [ -n "${HWSIM_KMS_MODE:-}" ]; then
  printf '[display]\ndrm_connector = "%s"\ndrm_mode = "%s"\n' "${HWSIM_KMS_CONNECTOR:-Virtual-1}" \
    "$HWSIM_KMS_MODE" >> "$work/hwsim.toml"
fi
player_args=(run --config "$work/hwsim.toml" --scene "$top/scene.toml" --display kms --input none
             --clock real --yaw 30 --pitch -10)
trap 'touch "$work/release"; [ -n "${pid:-}" ] && kill -KILL "$pid" 2>/dev/null; true' EXIT

case "$scenario" in
screen|fail)
  holder_start
  extra=(--duration 200)
  if [ "$scenario" = fail ]; then export PANOLIGHT_KMS_FAIL_AFTER=12; fi
  start_player player "${extra[@]}"
  hwsim_wait_trace_count "$trace" 5 120
  kill -STOP "$pid"
  shown=$(hwsim_trace_frames "$trace")
  during=$(crtc_state)
  [ "$during" != "$console" ] || hwsim_fail "the CRTC still shows the console while the player runs"
  hwsim_screendump "$work/screen.png"
  kill -CONT "$pid"
  hwsim_note "screendump with the player stopped after $shown frames; CRTC then: $during"
  status=0
  if [ "$scenario" = screen ]; then
    hwsim_wait_trace_count "$trace" $((shown + 3)) 60
    HWSIM_APP_PID=
    kill -TERM "$pid"
    wait "$pid" || status=$?
    [ "$status" = 0 ] || { tail -n 20 "$log" >&2; hwsim_fail "panolight run exited $status after SIGTERM"; }
    expect_log "$log" "signal 15: stopping" "the SIGTERM stop"
    when="after SIGTERM"
  else
    HWSIM_APP_PID=
    for i in $(seq 1 600); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    wait "$pid" || status=$?
    [ "$status" = 1 ] || { tail -n 20 "$log" >&2; hwsim_fail "panolight run exited $status, expected 1 (failure)"; }
    expect_log "$log" "present: kms: present failed on purpose after 12 frames" "the failure named"
    when="after a failure (exit 1)"
  fi
  pid=
  check_player_log "$log"
  expect_console "$when"
  holder_stop
  host_check "$trace" --present --min-frames 8
  ;;
pacing)
  holder_start
  start_player player --frames "${HWSIM_KMS_FRAMES:-60}"
  HWSIM_APP_PID=
  status=0
  wait "$pid" || status=$?
  pid=
  [ "$status" = 0 ] || { tail -n 20 "$log" >&2; hwsim_fail "panolight run exited $status"; }
  expect_log "$log" "kms: ${HWSIM_KMS_CONNECTOR:-Virtual-1}, ${HWSIM_KMS_MODE}@" "the configured connector and mode"
  check_player_log "$log"
  expect_console "after a normal exit"
  holder_stop
  refresh=$(grep -Eo "kms: Virtual-1, [0-9]+x[0-9]+@[0-9.]+" "$log" | sed 's/.*@//')
  host_check "$trace" --present --refresh-hz "$refresh" --min-frames "${HWSIM_KMS_FRAMES:-60}"
  ;;
hd)
  printf '[display]\ndrm_connector = "Virtual-1"\ndrm_mode = "1920x1080"\n' >> "$work/hwsim.toml"
  holder_start
  start_player player --frames 3
  HWSIM_APP_PID=
  status=0
  wait "$pid" || status=$?
  pid=
  [ "$status" = 0 ] || { tail -n 20 "$log" >&2; hwsim_fail "panolight run at 1920x1080 exited $status"; }
  expect_log "$log" "kms: Virtual-1, 1920x1080@" "the 1920x1080 mode"
  check_player_log "$log"
  expect_console "after a normal exit at 1920x1080"
  holder_stop
  host_check "$trace" --present --min-frames 3
  ;;
badmode)
  printf '[display]\ndrm_connector = "Virtual-1"\ndrm_mode = "1234x567"\n' >> "$work/hwsim.toml"
  status=0
  "$app" "${player_args[@]}" --frames 1 > "$work/badmode.log" 2>&1 || status=$?
  [ "$status" != 0 ] || hwsim_fail "a mode the connector lacks: exit 0"
  expect_log "$work/badmode.log" "kms: /dev/dri/card0: Virtual-1: .*1234x567" "the error names the connector and the mode"
  [ "$(grep -c . "$work/badmode.log")" -lt 30 ] || hwsim_fail "badmode: a long log for one error"
  hwsim_note "ok: exit $status, $(grep -E '1234x567' "$work/badmode.log" | tail -n 1)"
  expect_console "after the refused mode"
  sed -i 's/^drm_connector = .*/drm_connector = "HDMI-A-9"/; s/^drm_mode = .*/drm_mode = ""/' "$work/hwsim.toml"
  status=0
  "$app" "${player_args[@]}" --frames 1 > "$work/badconn.log" 2>&1 || status=$?
  [ "$status" != 0 ] || hwsim_fail "a connector that does not exist: exit 0"
  expect_log "$work/badconn.log" "HDMI-A-9" "the error names the connector"
  hwsim_note "ok: exit $status, $(grep -E 'HDMI-A-9' "$work/badconn.log" | tail -n 1)"
  expect_console "after the refused connector"
  ;;
master)
  start_player first --duration 200
  hwsim_wait_trace_count "$trace" 3 120
  first_trace=$trace first_pid=$pid first_log=$log
  status=0
  "$app" "${player_args[@]}" --frames 1 > "$work/second.log" 2>&1 || status=$?
  [ "$status" != 0 ] || hwsim_fail "the second player on the same device exited 0"
  expect_log "$work/second.log" "cannot become DRM master on /dev/dri/card0 .*DRM master is held by another program" \
    "a clear error"
  hwsim_note "ok: second player exit $status: $(grep -o 'cannot become DRM master.*' "$work/second.log")"
  n=$(hwsim_trace_frames "$first_trace")
  hwsim_wait_trace_count "$first_trace" $((n + 5)) 60
  hwsim_note "ok: the first player went on presenting ($n -> $(hwsim_trace_frames "$first_trace") frames)"
  HWSIM_APP_PID=
  kill -KILL "$first_pid"
  wait "$first_pid" 2>/dev/null || true
  pid=
  sleep 0.5
  expect_console "by the kernel after the player was killed (SIGKILL)"
  host_check "$first_trace" --present --min-frames 8
  ;;
enomem)
  hwsim_modprobe drm_ttm_helper ttm drm_vram_helper bochs
  for i in $(seq 1 100); do [ -e /dev/dri/card1 ] && break; sleep 0.05; done
  [ -e /dev/dri/card1 ] || hwsim_fail "bochs loaded but no /dev/dri/card1 (run with HWSIM_KMS_EXTRA_DEVICE)"
  card1() { "$probe" --device /dev/dri/card1 state | grep '^crtc' | tr '\n' ' '; }
  console1=$(card1)
  hwsim_note "card1 (bochs, default vgamem) before the player: $console1"
  # No drm_connector: the kernel numbers connector names across devices (card1's is Virtual-2).
  printf '[display]\ndrm_device = "/dev/dri/card1"\ndrm_mode = "1920x1080"\n' >> "$work/hwsim.toml"
  start_player player --frames 3
  HWSIM_APP_PID=
  status=0
  wait "$pid" || status=$?
  pid=
  [ "$status" = 1 ] || { tail -n 20 "$log" >&2; hwsim_fail "1920x1080 on 16 MB of vgamem: exit $status, expected 1"; }
  expect_log "$log" "kms: Virtual-[0-9]+, 1920x1080@[0-9.]+, CRTC [0-9]+, atomic" "the modeset at 1920x1080"
  expect_log "$log" "Virtual-[0-9]+: the first page flip failed: out of video memory \(ENOMEM\) at 1920x1080: two buffers of it take 2 x 7.9 MiB = 15.8 MiB .*drm_mode" \
    "one line naming the mode and the memory"
  [ "$(grep -c . "$log")" -lt 30 ] || hwsim_fail "enomem: a long log for one error"
  hwsim_note "ok: exit 1: $(grep -o 'the first page flip failed.*' "$log" | head -n 1)"
  # card1's CRTC is not compared: fbcon is on card0, card1's CRTC was off before, and on the last
  # close the kernel's fbdev emulation sets its own mode there (seen: fb=37 320x240@75).
  hwsim_note "card1 after the player: $(card1)"
  ;;
*) hwsim_fail "kms.sh: unknown scenario '$scenario'" ;;
esac
trap - EXIT
echo "kms $1 ($driver, $method): PASS (guest part)"
}

failed=
for one in ${scenarios//,/ }; do
  work="$top/$one"
  rm -rf "$work"
  mkdir -p "$work"
  t1=$(uptime_s)
  status=0
  ( run_scenario "$one" ) > "$work/guest.log" 2>&1 || status=$?
  echo "$status" > "$work/guest-status"
  sed "s/^/[$one] /" "$work/guest.log" >&2
  hwsim_note "scenario $one: status $status in $(awk -v a="$t1" -v b="$(uptime_s)" 'BEGIN { printf "%.1f", b - a }') s (guest uptime $(uptime_s) s)"
  [ "$status" = 0 ] || failed="$failed $one"
done
[ -z "$failed" ] || hwsim_fail "kms scenarios failed:$failed"
echo "kms $scenarios ($driver): PASS (guest part)"
