#!/bin/sh
# booth_cli.sh PANOLIGHT SOURCE_DIR WORK_DIR: the booth set-up commands end to end. Each check
# prints what it ran; the first failure exits 1 naming it.
set -u
P=$1
SRC=$2
W=$3
rm -rf "$W"
mkdir -p "$W"
fail() { echo "booth_cli: FAIL: $*"; exit 1; }
# expect CODE PATTERN CMD...: runs CMD, wants exit CODE and PATTERN (grep -E) in its output.
expect() {
  code=$1 pat=$2
  shift 2
  echo "+ $*"
  "$@" > "$W/out.txt" 2>&1
  rc=$?
  cat "$W/out.txt"
  [ "$rc" -eq "$code" ] || fail "exit $rc, expected $code: $*"
  grep -Eq -- "$pat" "$W/out.txt" || fail "no /$pat/ in the output of: $*"
}

# fit: the worked example; the scene it writes loads (overlay reads it).
cp "$SRC/docs/fit_example/points.toml" "$W/points.toml"
sed -i "s|\"../../content/|\"$SRC/content/|" "$W/points.toml"
expect 0 "max residual 0\.[0-9]+ px" "$P" fit "$W/points.toml" --out "$W/fitted.toml"
expect 0 "fit.window\[0\].corners\[3\]" "$P" fit "$W/points.toml" --out "$W/fitted.toml"
grep -q "yaw_deg = " "$W/fitted.toml" || fail "no yaw_deg in the fitted scene"
expect 0 "overlay: wrote" "$P" overlay --scene "$W/fitted.toml" --size 512x256 --out "$W/fitted_overlay.png"
[ -s "$W/fitted_overlay.png" ] || fail "no overlay PNG"
# fit: one mark 40 px off, bound 3 px: refused, naming it; a looser bound takes it.
sed "s|\[2559.8, 1341.3\]|[2599.8, 1341.3]|" "$W/points.toml" > "$W/bad.toml"
expect 1 "bad.toml:[0-9]+: key 'fit.floor_corners\[1\]': no room fits the points: this one is [0-9.]+ px" \
  "$P" fit "$W/bad.toml" --out "$W/bad_scene.toml"
[ -e "$W/bad_scene.toml" ] && fail "a refused fit wrote its scene"
expect 0 "max residual" "$P" fit "$W/bad.toml" --out "$W/bad_scene.toml" --max-residual-px 100
# fit: too few points, a point outside, two corners at one place, a window on the floor.
sed "s|floor_corners = \[\[1535.3, 1341.3\], |floor_corners = [|; s|, \[510.5, 1341.3\]\]|]|" "$W/points.toml" > "$W/few.toml"
expect 1 "key 'fit.floor_corners': too few points: the floor needs 3 to 4 \(got 2\)" "$P" fit "$W/few.toml" --out "$W/x.toml"
sed "s|\[3583.8, 1341.3\]|[4583.8, 1341.3]|" "$W/points.toml" > "$W/outside.toml"
expect 1 "key 'fit.floor_corners\[2\]': \(4583.8, 1341.3\) is outside the image \(4096 x 2048" "$P" fit "$W/outside.toml" --out "$W/x.toml"
sed "s|\[510.5, 1341.3\]|[1535.5, 1341.4]|" "$W/points.toml" > "$W/same.toml"
expect 1 "key 'fit.floor_corners\[3\]': two corners at one place" "$P" fit "$W/same.toml" --out "$W/x.toml"
sed "s|corners = \[\[3906.3, 1177.5\], \[3905.9, 840.3\], \[188.8, 839.8\], \[189.9, 1177.3\]\]|corners = [[1000, 1900], [1100, 1900], [1100, 1950], [1000, 1950]]|" \
  "$W/points.toml" > "$W/floorwin.toml"
expect 1 "falls on no wall: its ray meets the floor" "$P" fit "$W/floorwin.toml" --out "$W/x.toml"

# render --overlay: the view with the model's lines.
expect 0 "render: wrote" "$P" render --scene "$SRC/content/brick_room/scene.toml" --view 20,-10,70 --size 320x180 \
  --overlay --out "$W/view_overlay.png"
[ -s "$W/view_overlay.png" ] || fail "no render --overlay PNG"

# devices: this machine; then a fake tree with a PowerMate and a screen.
expect 0 "input auto: " "$P" devices
R=$W/root
mkdir -p "$R/sys/class/input/event1/device/capabilities" "$R/dev/input" "$R/sys/class/drm/card0" \
  "$R/sys/class/drm/card0-HDMI-A-1" "$R/dev/dri/by-path"
echo "Griffin PowerMate" > "$R/sys/class/input/event1/device/name"
echo "80" > "$R/sys/class/input/event1/device/capabilities/rel"
: > "$R/dev/input/event1"
echo connected > "$R/sys/class/drm/card0-HDMI-A-1/status"
printf '1920x1080\n1280x720\n' > "$R/sys/class/drm/card0-HDMI-A-1/modes"
: > "$R/dev/dri/card0"
ln -s ../card0 "$R/dev/dri/by-path/platform-gpu-card"
expect 0 "--input evdev:name=Griffin PowerMate" "$P" devices --root "$R"
expect 0 "input auto: took evdev:name=Griffin PowerMate, /dev/input/event1 .*: the only knob found" "$P" devices --root "$R"
expect 0 "drm_device = \"/dev/dri/by-path/platform-gpu-card\"  drm_connector = \"HDMI-A-1\"  drm_mode = \"1920x1080\"" \
  "$P" devices --root "$R"

# run --input auto: says what it found (no knob here: the demo runs by itself).
expect 0 "input auto: " "$P" run --input auto --display headless --size 160x90 --frames 3 --clock fixed:30
echo "booth_cli: all checks passed"
