#!/usr/bin/env bash
# kms_host.sh WORK DRIVER WxH[,OPTS] SCENARIO (host side of a hwsim.kms_* test): boots the guest
# with a display device (DRIVER bochs: -device bochs-display; virtio-gpu: -device virtio-gpu-pci;
# its preferred mode WxH, more device options OPTS, e.g. refresh_rate=2000 in mHz) and a QMP socket, runs tests/hwsim/kms.sh SCENARIO DRIVER in it, and for
# the screen scenarios compares the guest's QMP screendump with the same frame rendered headless
# here: at most 1/255 on at most 0.1% of the pixels. Extra run-guest.sh options come from
# HWSIM_RUN_GUEST_ARGS (the build folder to share). Needs the environment CTest sets
# (tests/hwsim/CMakeLists.txt): PANOLIGHT_BIN, HWSIM_COMPARE_SCREEN, HWSIM_LIB, ...
set -euo pipefail
work=${1:?work folder}
driver=${2:?driver}
size=${3:?WxH}
scenario=${4:?scenario}
opts=
case "$size" in *,*) opts=,${size#*,}; size=${size%%,*} ;; esac
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
w=${size%x*} h=${size#*x}
case "$driver" in
  bochs) device="bochs-display,xres=$w,yres=$h,xmax=640,ymax=480$opts" ;;
  virtio-gpu) device="virtio-gpu-pci,xres=$w,yres=$h$opts" ;;
  *) echo "kms_host.sh: unknown driver '$driver'" >&2; exit 2 ;;
esac
mkdir -p "$work"
rm -f "$work/screen.png" "$work/reference.png"
read -r -a extra <<< "${HWSIM_RUN_GUEST_ARGS:-}"
"$root/scripts/hwsim/run-guest.sh" --timeout 240 --work "$work" --qmp --qemu-arg -device --qemu-arg "$device" \
  ${extra[@]+"${extra[@]}"} "$here/kms.sh" "$scenario" "$driver"
case "$scenario" in screen|fail) ;; *) exit 0 ;; esac

# The reference: the same player, scene, config, view and size, headless on the host. The guest's
# CPU has no AVX/FMA (run-guest.sh), so llvmpipe here takes the same SSE4.1 code paths: with AVX2
# and FMA 1.6% of the pixels differed by 1/255 (rounding), with this 0.016%. It draws into a
# pbuffer (PANOLIGHT_HEADLESS_PBUFFER=1), which Mesa rasterizes in the scanout buffer's
# orientation (y-inverted against an FBO): against the FBO the mesh view pass's interpolated
# coordinates rounded 19 of 76800 pixels differently (one by 2/255); against the pbuffer none.
PANOLIGHT_HEADLESS_PBUFFER=1 GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 "${PANOLIGHT_BIN:?}" run --config "$work/hwsim.toml" --scene "$work/scene.toml" --display headless --size "$size" \
  --input none --clock real --yaw 30 --pitch -10 --frames 3 --screenshot "2:$work/reference.png" \
  > "$work/reference.log" 2>&1 || { cat "$work/reference.log" >&2; echo "FAIL: the headless reference" >&2; exit 1; }
# At most 0.1% of the pixels differ, by at most 1/255 (issue 14's bound).
"${HWSIM_COMPARE_SCREEN:?}" "$work/screen.png" "$work/reference.png" 1 0.001 ||
  { echo "FAIL: what the screen showed differs from the headless frame" >&2; exit 1; }
echo "kms_host: $scenario on $driver: PASS"
