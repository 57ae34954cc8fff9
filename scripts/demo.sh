#!/usr/bin/env bash
# demo.sh: sets up panolight (apt-get + build) and runs the bundled brick room in demo mode on
# the best display there is: KMS on a kiosk, else an X11 window (DISPLAY set), else headless.
# Headless writes one frame a second of simulated time to out/demo/ and prints where.
# Extra arguments go to `panolight run` (e.g. --input keyboard, --input gpio:...).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh"
exec "$here/build/firmware_app/panolight" run --display auto --demo \
  --headless-out "$here/out/demo" "$@"
