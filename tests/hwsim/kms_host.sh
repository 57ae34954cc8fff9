#!/usr/bin/env bash
# kms_host.sh [--record] WORK DRIVER WxH[,OPTS] SCENARIO[,SCENARIO...] (host side of the
# hwsim.kms_* tests): boots the guest once with a display device (DRIVER bochs: -device
# bochs-display; virtio-gpu: -device virtio-gpu-pci; its preferred mode WxH, more device options
# OPTS, e.g. refresh_rate=2000 in mHz or vgamem=32M; HWSIM_KMS_EXTRA_DEVICE: one more device) and
# a QMP socket, runs tests/hwsim/kms.sh with the scenarios in it, and checks each on the host
# (tests/hwsim/scenarios_host.sh: its guest part, its trace, its screendump against the headless
# frame). Needs the environment CTest sets (tests/hwsim/CMakeLists.txt).
set -euo pipefail
record=()
if [ "${1:-}" = --record ]; then record=(--record); shift; fi
work=${1:?work folder}
driver=${2:?driver}
size=${3:?WxH}
scenarios=${4:?scenario}
opts=
case "$size" in *,*) opts=,${size#*,}; size=${size%%,*} ;; esac
here=$(cd "$(dirname "$0")" && pwd)
w=${size%x*} h=${size#*x}
case "$driver" in
  bochs) device="bochs-display,xres=$w,yres=$h$opts" ;;
  virtio-gpu) device="virtio-gpu-pci,xres=$w,yres=$h$opts" ;;
  *) echo "kms_host.sh: unknown driver '$driver'" >&2; exit 2 ;;
esac
devices=(--qemu-arg -device --qemu-arg "$device")
# HWSIM_KMS_EXTRA_DEVICE: one more display device (kms.sh's enomem scenario: a second bochs)
if [ -n "${HWSIM_KMS_EXTRA_DEVICE:-}" ]; then devices+=(--qemu-arg -device --qemu-arg "$HWSIM_KMS_EXTRA_DEVICE"); fi
exec "$here/scenarios_host.sh" ${record[@]+"${record[@]}"} "$work" "$scenarios" --qmp "${devices[@]}" \
  -- "$here/kms.sh" "$scenarios" "$driver"
