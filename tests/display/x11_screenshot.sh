#!/bin/bash
# x11_screenshot.sh PANOLIGHT COMPARE WORKDIR: renders the bundled room in an X11 window (read back
# from the window's framebuffer) and headless, and requires the two to match (max diff 1/255).
# Starts its own Xvfb when DISPLAY is unset, on the first free display number from :90.
set -u
panolight=$1
compare=$2
dir=$3
mkdir -p "$dir"
xvfb_pid=""
cleanup() { if [ -n "$xvfb_pid" ]; then kill "$xvfb_pid" 2>/dev/null; wait "$xvfb_pid" 2>/dev/null; fi; }
trap cleanup EXIT
if [ -z "${DISPLAY:-}" ]; then
    for n in $(seq 90 130); do
        if [ ! -e "/tmp/.X$n-lock" ] && [ ! -e "/tmp/.X11-unix/X$n" ]; then break; fi
    done
    Xvfb ":$n" -screen 0 640x480x24 -nolisten tcp >"$dir/xvfb.log" 2>&1 &
    xvfb_pid=$!
    export DISPLAY=":$n"
    for _ in $(seq 1 50); do
        [ -e "/tmp/.X11-unix/X$n" ] && break
        sleep 0.1
    done
    if [ ! -e "/tmp/.X11-unix/X$n" ]; then echo "Xvfb :$n did not start"; cat "$dir/xvfb.log"; exit 1; fi
fi
scene=$(dirname "$0")/../../content/brick_room/scene.toml
args=(render --scene "$scene" --view 20,-10,70 --size 200x150 --method exact)
"$panolight" "${args[@]}" --display x11 --out "$dir/x11.png" || exit 1
PANOLIGHT_HEADLESS_PBUFFER=1 "$panolight" "${args[@]}" --display headless --out "$dir/headless.png" || exit 1
# The headless frame goes into a pbuffer (PANOLIGHT_HEADLESS_PBUFFER=1), not the FBO: Mesa
# rasterizes a window (or a KMS scanout buffer or a pbuffer) y-inverted against an FBO, and the
# mesh view pass's interpolated texture coordinates round differently there (against the FBO 3 of
# 30000 pixels were 2/255 off; against the pbuffer none differ). The product bound is 2/255
# against the CPU reference (docs/rendering.md).
"$compare" "$dir/x11.png" "$dir/headless.png" 1
