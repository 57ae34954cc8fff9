#!/usr/bin/env bash
# kms_host.sh [--record] WORK DRIVER WxH[,OPTS] SCENARIO[,SCENARIO...] (host side of the
# hwsim.kms_* tests): boots the guest once with a display device (DRIVER bochs: -device
# bochs-display; virtio-gpu: -device virtio-gpu-pci; its preferred mode WxH, more device options
# OPTS, e.g. refresh_rate=2000 in mHz or vgamem=32M) and a QMP socket, runs tests/hwsim/kms.sh
# with the scenarios in it, then checks each scenario here: its guest part passed, its trace
# (check_trace.py, from WORK/SCENARIO/check-args) and, for the screen scenarios, the guest's QMP
# screendump against the same frame rendered headless: at most 1/255 on at most 0.1% of the pixels.
# Each scenario's verdict goes to WORK/SCENARIO/result (0 = pass) with its log in
# WORK/SCENARIO/result.log (tests/hwsim/kms_result.sh prints them: one CTest test a scenario).
# Exit status: 0 when every scenario passed; with --record, 0 when the guest ran and every
# scenario has its verdict (the CTest fixture), whatever they are.
# Extra run-guest.sh options come from HWSIM_RUN_GUEST_ARGS (the build folder to share). Needs the
# environment CTest sets (tests/hwsim/CMakeLists.txt): PANOLIGHT_BIN, HWSIM_COMPARE_SCREEN, ...
set -euo pipefail
record=0
if [ "${1:-}" = --record ]; then record=1; shift; fi
work=${1:?work folder}
driver=${2:?driver}
size=${3:?WxH}
scenarios=${4:?scenario}
opts=
case "$size" in *,*) opts=,${size#*,}; size=${size%%,*} ;; esac
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
w=${size%x*} h=${size#*x}
case "$driver" in
  bochs) device="bochs-display,xres=$w,yres=$h$opts" ;;
  virtio-gpu) device="virtio-gpu-pci,xres=$w,yres=$h$opts" ;;
  *) echo "kms_host.sh: unknown driver '$driver'" >&2; exit 2 ;;
esac
mkdir -p "$work"
for one in ${scenarios//,/ }; do rm -rf "${work:?}/$one"; done
read -r -a extra <<< "${HWSIM_RUN_GUEST_ARGS:-}"
# HWSIM_KMS_EXTRA_DEVICE: one more display device (kms.sh's enomem scenario: a second bochs)
if [ -n "${HWSIM_KMS_EXTRA_DEVICE:-}" ]; then extra+=(--qemu-arg -device --qemu-arg "$HWSIM_KMS_EXTRA_DEVICE"); fi
t0=$(date +%s.%N)
guest=0
"$root/scripts/hwsim/run-guest.sh" --timeout 400 --work "$work" --qmp --qemu-arg -device --qemu-arg "$device" \
  ${extra[@]+"${extra[@]}"} "$here/kms.sh" "$scenarios" "$driver" || guest=$?
echo "kms_host: guest ($scenarios) finished with status $guest after $(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s"

check_scenario() { # SCENARIO: the host's part; prints what it finds, fails on the first problem
  local one=$1 dir="$work/$1" status
  [ -f "$dir/guest-status" ] || { echo "FAIL: the guest did not run scenario $one (guest status $guest)"; return 1; }
  status=$(cat "$dir/guest-status")
  cat "$dir/guest.log"
  [ "$status" = 0 ] || { echo "FAIL: scenario $one failed in the guest (status $status)"; return 1; }
  if [ -f "$dir/check-args" ]; then
    mapfile -t args < "$dir/check-args"
    /usr/bin/python3 "${HWSIM_CHECK_TRACE:?}" "${args[@]}" || { echo "FAIL: check_trace.py ${args[*]}"; return 1; }
  fi
  case "${one%-legacy}" in screen|fail) ;; *) echo "kms_host: $one on $driver: PASS"; return 0 ;; esac
  # The reference: the same player, scene, config, view and size, headless on the host. The
  # guest's CPU has no AVX/FMA (run-guest.sh), so llvmpipe here takes the same SSE4.1 code paths:
  # with AVX2 and FMA 1.6% of the pixels differed by 1/255 (rounding), with this 0.016%. It draws
  # into a pbuffer (PANOLIGHT_HEADLESS_PBUFFER=1), which Mesa rasterizes in the scanout buffer's
  # orientation (y-inverted against an FBO): against the FBO the mesh view pass's interpolated
  # coordinates rounded 19 of 76800 pixels differently (one by 2/255); against the pbuffer none.
  PANOLIGHT_HEADLESS_PBUFFER=1 GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 "${PANOLIGHT_BIN:?}" run --config "$dir/hwsim.toml" \
    --scene "$work/scene.toml" --display headless --size "$size" --input none --clock real --yaw 30 --pitch -10 \
    --frames 3 --screenshot "2:$dir/reference.png" > "$dir/reference.log" 2>&1 ||
    { cat "$dir/reference.log"; echo "FAIL: the headless reference"; return 1; }
  # At most 0.1% of the pixels differ, by at most 1/255 (issue 14's bound).
  "${HWSIM_COMPARE_SCREEN:?}" "$dir/screen.png" "$dir/reference.png" 1 0.001 ||
    { echo "FAIL: what the screen showed differs from the headless frame"; return 1; }
  echo "kms_host: $one on $driver: PASS"
}

failed=
for one in ${scenarios//,/ }; do
  mkdir -p "$work/$one"
  status=0
  check_scenario "$one" > "$work/$one/result.log" 2>&1 || status=$?
  echo "$status" > "$work/$one/result"
  [ "$record" = 1 ] || cat "$work/$one/result.log"
  [ "$status" = 0 ] || failed="$failed $one"
done
echo "kms_host: scenarios $scenarios on $driver: ${failed:+failed:$failed}${failed:-all passed}"
if [ "$record" = 1 ]; then
  # The fixture fails only when the guest did not run the job at all (no verdicts to read).
  case "$guest" in 0|1) exit 0 ;; *) exit "$guest" ;; esac
fi
[ -z "$failed" ]
