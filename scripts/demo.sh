#!/usr/bin/env bash
# demo.sh: sets up panolight (apt-get + build) and runs the bundled brick room in demo mode on
# the best display there is: KMS on a kiosk, else an X11 window (DISPLAY set), else headless.
# Headless writes one frame a second of simulated time to out/demo/ and prints where.
# Extra arguments go to `panolight run` (e.g. --input keyboard, --input gpio:...).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh"
# As the kiosk's systemd unit: glibc's large blocks on transparent huge pages where the kernel
# offers them, a faster start (docs/performance.md, "Start-up"); kept if the caller set its own.
export GLIBC_TUNABLES=${GLIBC_TUNABLES:-glibc.malloc.hugetlb=1}
exec "$here/build/firmware_app/panolight" run --display auto --demo \
  --headless-out "$here/out/demo" "$@"
