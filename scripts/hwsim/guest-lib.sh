# guest-lib.sh: shell helpers for the hwsim test scripts (sourced, bash). They run inside the
# hwsim guest (run-guest.sh) or on a real board with gpio-sim / uhid (docs/hwsim.md).
#   hwsim_gpio_sim_create LABEL NAME...   a gpio-sim chip through configfs, one line per NAME
#   hwsim_gpio_sim_remove LABEL
#   hwsim_wait_line_used LABEL NAME SEC   until some process has requested line NAME
#   hwsim_fail MESSAGE                    print "FAIL: MESSAGE" and exit 1

hwsim_fail() { echo "FAIL: $*" >&2; exit 1; }
hwsim_note() { echo "hwsim: [$(cut -d" " -f1 /proc/uptime 2>/dev/null)] $*" >&2; }

hwsim_configfs=/sys/kernel/config/gpio-sim

hwsim_gpio_sim_create() { # LABEL NAME...: one bank, lines 0..n-1 named in order, pulled down
  local label=$1; shift
  local dev="$hwsim_configfs/$label" i=0 name
  [ -d "$hwsim_configfs" ] ||
    hwsim_fail "no $hwsim_configfs (gpio-sim module not loaded or configfs not mounted)"
  [ -d "$dev" ] && hwsim_gpio_sim_remove "$label"
  mkdir "$dev" "$dev/bank0" || hwsim_fail "cannot create $dev"
  echo "$label" > "$dev/bank0/label"
  echo "$#" > "$dev/bank0/num_lines"
  for name in "$@"; do
    mkdir "$dev/bank0/line$i"
    echo "$name" > "$dev/bank0/line$i/name"
    i=$((i + 1))
  done
  echo 1 > "$dev/live" || hwsim_fail "gpio-sim refused to bring $label live"
  hwsim_note "gpio-sim chip $label: $(cat "$dev/dev_name")/$(cat "$dev/bank0/chip_name") lines $*"
}

hwsim_gpio_sim_remove() { # LABEL
  local dev="$hwsim_configfs/$1" l
  [ -d "$dev" ] || return 0
  echo 0 > "$dev/live" 2>/dev/null || true
  for l in "$dev"/bank*/line*; do [ -d "$l" ] && rmdir "$l"; done
  for l in "$dev"/bank*; do [ -d "$l" ] && rmdir "$l"; done
  rmdir "$dev"
}

hwsim_wait_line_used() { # LABEL NAME SECONDS: wait until gpioinfo shows NAME as "used"
  local label=$1 name=$2 deadline=$(( $(date +%s) + $3 ))
  while [ "$(date +%s)" -le "$deadline" ]; do
    gpioinfo "$label" 2>/dev/null | grep -F "\"$name\"" | grep -q '\[used' && return 0
    sleep 0.05
  done
  hwsim_fail "line $name of $label not requested by anyone within $3 s"
}

# hwsim_write_config FILE: a panolight.toml that pins what the trace checks assume (2 degrees a
# detent starting on the azimuth axis, no demo mode), whatever the defaults become.
hwsim_write_config() {
  cat > "$1" <<'TOML'
# written by scripts/hwsim/guest-lib.sh for the hwsim lane
[knob]
mode = "azimuth"
degrees_per_detent = 2.0
long_press_cycles = true
[demo]
idle_timeout_s = 0
TOML
}

# hwsim_trace_detents TRACE: the detents of the trace's last complete line ("" if none yet)
hwsim_trace_detents() {
  [ -s "$1" ] || return 0
  tail -n 2 "$1" | grep '}$' | tail -n 1 | sed -n 's/.*"detents":\(-\{0,1\}[0-9]*\).*/\1/p'
}

# hwsim_app_alive: fails at once (with the log's tail) when the player started in the background
# as HWSIM_APP_PID (log HWSIM_APP_LOG) has exited, instead of waiting out a timeout.
hwsim_app_alive() {
  [ -z "${HWSIM_APP_PID:-}" ] && return 0
  kill -0 "$HWSIM_APP_PID" 2>/dev/null && return 0
  local status=0
  wait "$HWSIM_APP_PID" || status=$?
  [ -n "${HWSIM_APP_LOG:-}" ] && tail -n 20 "$HWSIM_APP_LOG" >&2
  hwsim_fail "panolight run exited early (status $status)"
}

# hwsim_stop_app: SIGTERM to the player started as HWSIM_APP_PID (failing at once, with its log,
# when it had already exited) and waits for it; its exit status goes to hwsim_app_status.
hwsim_stop_app() {
  hwsim_app_alive
  local app_pid=$HWSIM_APP_PID
  HWSIM_APP_PID=
  kill -TERM "$app_pid"
  hwsim_app_status=0
  wait "$app_pid" || hwsim_app_status=$?
}

# hwsim_wait_trace_detents TRACE N SECONDS: until the trace's detents reach N
hwsim_wait_trace_detents() {
  local deadline=$(( $(date +%s) + $3 )) got=
  while [ "$(date +%s)" -le "$deadline" ]; do
    hwsim_app_alive
    got=$(hwsim_trace_detents "$1")
    [ "$got" = "$2" ] && return 0
    sleep 0.1
  done
  hwsim_fail "trace $1: detents ${got:-none} after $3 s, expected $2"
}

# hwsim_trace_plateau_s TRACE N [HOLD_S]: for how long (trace time, seconds) the trace's last
# complete lines have held detents N (0 when the last shows another value); with HOLD_S, exits 0
# only when that is at least HOLD_S. One awk over the file: the waits below poll it, and under
# TCG every process a poll starts is time the player does not get (a tail|grep|sed|awk poll every
# 0.1 s stretched the evdev scenarios from 22 to 34-50 s).
hwsim_trace_plateau_s() {
  [ -s "$1" ] || { echo 0; [ -z "${3:-}" ]; return; }
  awk -v n="$2" -v h="${3:-0}" '/}$/ {
      if (match($0, /"t":[0-9.]+/)) t = substr($0, RSTART + 4, RLENGTH - 4) + 0
      if (match($0, /"detents":-?[0-9]+/)) d = substr($0, RSTART + 10, RLENGTH - 10) + 0
      if (d == n) { if (!run) first = t; run = 1; last = t } else run = 0
    }
    END { s = run ? last - first : 0; printf "%.3f\n", s; exit !(run && s >= h) }' "$1"
}

# hwsim_wait_trace_plateau TRACE N HOLD_S SECONDS: until the trace has held detents N for HOLD_S
# of its own time. A knob that turns on only then makes a plateau check_trace.py counts (one of at
# least --min-plateau-s) whatever the host's load; a fixed wait in the knob did not always (a
# frame of 0.3-0.6 s under TCG at load 13 left a 0.8 s hold under 0.3 s of trace).
hwsim_wait_trace_plateau() {
  local deadline=$(( $(date +%s) + $4 )) got=0
  while [ "$(date +%s)" -le "$deadline" ]; do
    hwsim_app_alive
    got=$(hwsim_trace_plateau_s "$1" "$2" "$3") && return 0
    sleep 0.2
  done
  hwsim_fail "trace $1: detents $2 held for ${got} s after $4 s, expected $3 s (last: $(hwsim_trace_detents "$1"))"
}

# hwsim_wait_trace_frames TRACE SECONDS: until the player has written its first frame
hwsim_wait_trace_frames() {
  local deadline=$(( $(date +%s) + $2 ))
  while [ "$(date +%s)" -le "$deadline" ]; do
    hwsim_app_alive
    [ -n "$(hwsim_trace_detents "$1")" ] && return 0
    sleep 0.2
  done
  hwsim_fail "trace $1: no frame within $2 s of starting panolight run"
}

# hwsim_wait_warm_up LOG SECONDS: until the player logged its shader warm-up (right after its
# first frame it draws every shader combination once, so that no variant compiles mid-turn:
# docs/hwsim.md, Known issues). Under TCG with a cold Mesa cache that takes seconds; a turn
# started before it ends waits in the kernel's queue, and v1's 16 events overflow.
hwsim_wait_warm_up() {
  local deadline=$(( $(date +%s) + $2 ))
  while [ "$(date +%s)" -le "$deadline" ]; do
    hwsim_app_alive
    grep -q "shader warm-up" "$1" 2>/dev/null && return 0
    sleep 0.2
  done
  hwsim_fail "$1: no shader warm-up logged within $2 s of the first frame"
}

# hwsim_write_scene OUT: the bundled room (HWSIM_SCENE) with its panorama swapped for the small
# copy the build makes (HWSIM_SCENE_IMAGE), so that the light map is small enough for TCG.
hwsim_write_scene() {
  [ -f "${HWSIM_SCENE:-}" ] || hwsim_fail "no scene file HWSIM_SCENE='${HWSIM_SCENE:-}'"
  [ -f "${HWSIM_SCENE_IMAGE:-}" ] ||
    hwsim_fail "no small panorama HWSIM_SCENE_IMAGE='${HWSIM_SCENE_IMAGE:-}' (build target hwsim_data)"
  sed "s#^image = .*#image = \"$HWSIM_SCENE_IMAGE\"#" "$HWSIM_SCENE" > "$1"
  grep -q "^image = \"$HWSIM_SCENE_IMAGE\"" "$1" || hwsim_fail "$HWSIM_SCENE has no 'image = ' line to replace"
}

# hwsim_python ARGS...: Debian's python3 (a pyenv shim on PATH costs seconds under TCG)
hwsim_python() {
  if [ -x /usr/bin/python3 ]; then /usr/bin/python3 "$@"; else python3 "$@"; fi
}

hwsim_expect_gpiod_api() { # LOG: with HWSIM_GPIOD_API=N set (the v2 tests), the gpio backend's
  # open line in LOG must say "libgpiod vN": the binary really ran that API, not just linked it.
  [ -n "${HWSIM_GPIOD_API:-}" ] || return 0
  local i
  for i in $(seq 1 50); do grep -q "libgpiod v" "$1" 2>/dev/null && break; sleep 0.1; done
  grep -q "libgpiod v$HWSIM_GPIOD_API" "$1" ||
    hwsim_fail "the gpio backend did not run libgpiod v$HWSIM_GPIOD_API ($(grep -o 'libgpiod v[0-9]' "$1" | head -n 1))"
  hwsim_note "ok: the gpio backend ran libgpiod v$HWSIM_GPIOD_API"
}

# --- Display devices (run-guest.sh --qemu-arg -device --qemu-arg bochs-display, --qmp) -------

# hwsim_modprobe MODULE...: loads modules (with their dependencies) from the guest image's own
# module tree (HWSIM_KMOD_ROOT, set by run-guest.sh): the boot loads only what every test needs.
hwsim_modprobe() {
  [ -d "${HWSIM_KMOD_ROOT:-}/lib/modules/$(uname -r)" ] ||
    hwsim_fail "no module tree for $(uname -r) under HWSIM_KMOD_ROOT='${HWSIM_KMOD_ROOT:-}'"
  local m
  for m in "$@"; do
    modprobe -d "$HWSIM_KMOD_ROOT" "$m" || hwsim_fail "modprobe $m failed"
  done
}

# hwsim_drm_load bochs|virtio-gpu: the DRM driver, then waits for /dev/dri/card0 and fbcon on it
hwsim_drm_load() {
  case "$1" in
    bochs) hwsim_modprobe drm drm_kms_helper ttm drm_ttm_helper drm_vram_helper bochs ;;
    virtio-gpu) hwsim_modprobe drm drm_kms_helper drm_shmem_helper virtio_dma_buf virtio-gpu ;;
    *) hwsim_fail "hwsim_drm_load: unknown driver '$1'" ;;
  esac
  local i
  for i in $(seq 1 100); do [ -e /dev/dri/card0 ] && [ -e /dev/fb0 ] && return 0; sleep 0.05; done
  hwsim_fail "$1 loaded but no /dev/dri/card0 and /dev/fb0 within 5 s"
}

# hwsim_qmp JSON: one QMP command through the host (run-guest.sh --qmp); prints QEMU's answer
hwsim_qmp() {
  local work=${HWSIM_WORK:?} id req rep i
  id=$(date +%s%N)
  req="$work/hwsim-host-req.$id"
  rep="$work/hwsim-host-rep.$id"
  printf '%s\n' "$1" > "$work/.hwsim-req.$id" && mv "$work/.hwsim-req.$id" "$req" # complete when seen
  for i in $(seq 1 600); do
    if [ -s "$rep" ]; then
      cat "$rep"
      grep -q '"error"' "$rep" && return 1
      return 0
    fi
    sleep 0.05
  done
  hwsim_fail "no answer from the host to QMP $1 within 30 s (run-guest.sh --qmp?)"
}

# hwsim_screendump FILE.png: what QEMU's display shows now (QMP screendump)
hwsim_screendump() {
  hwsim_qmp "{\"execute\":\"screendump\",\"arguments\":{\"filename\":\"$1\",\"format\":\"png\"}}" > /dev/null ||
    hwsim_fail "QMP screendump to $1 failed"
  [ -s "$1" ] || hwsim_fail "QMP screendump wrote no $1"
}

# hwsim_trace_frames TRACE: the number of complete lines in TRACE
hwsim_trace_frames() {
  [ -s "$1" ] || { echo 0; return 0; }
  grep -c '}$' "$1"
}

# hwsim_wait_trace_count TRACE N SECONDS: until TRACE has N frames
hwsim_wait_trace_count() {
  local deadline=$(( $(date +%s) + $3 ))
  while [ "$(date +%s)" -le "$deadline" ]; do
    hwsim_app_alive
    [ "$(hwsim_trace_frames "$1")" -ge "$2" ] && return 0
    sleep 0.1
  done
  hwsim_fail "trace $1: $(hwsim_trace_frames "$1") frames after $3 s, expected $2"
}

# --- Several scenarios in one boot (the CTest fixture pattern, tests/hwsim/scenarios_host.sh) --

# hwsim_host_check ARGS...: check_trace.py's arguments for this scenario, run on the host
# afterwards (Python under TCG costs 2-5 s a call); written to $work/check-args.
hwsim_host_check() {
  printf '%s\n' "$@" > "${work:?}/check-args"
}

# hwsim_run_scenarios FUNCTION SCENARIO[,SCENARIO...]: runs FUNCTION SCENARIO for each in a
# subshell (hwsim_fail ends only that one) with work=$HWSIM_WORK/SCENARIO, a fresh folder; its
# output goes to SCENARIO/guest.log, its status to SCENARIO/guest-status (the host reads both).
# Fails (after running them all) when any failed.
hwsim_run_scenarios() {
  local fn=$1 all=${HWSIM_WORK:-/tmp} one status t1 failed=
  for one in ${2//,/ }; do
    work="$all/$one"
    rm -rf "$work"
    mkdir -p "$work"
    t1=$(cut -d' ' -f1 /proc/uptime)
    status=0
    ( "$fn" "$one" ) > "$work/guest.log" 2>&1 || status=$?
    echo "$status" > "$work/guest-status"
    sed "s/^/[$one] /" "$work/guest.log" >&2
    hwsim_note "scenario $one: status $status in $(awk -v a="$t1" -v b="$(cut -d' ' -f1 /proc/uptime)" 'BEGIN { printf "%.1f", b - a }') s"
    [ "$status" = 0 ] || failed="$failed $one"
  done
  work=$all
  [ -z "$failed" ] || hwsim_fail "scenarios failed:$failed"
}
