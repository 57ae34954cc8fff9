#!/bin/sh
# fit_example.sh: the worked example of docs/content.md ("Fitting a room to its photo"): fits the
# bundled room from the marks in docs/fit_example/points.toml and draws the pictures in docs/img/
# (the marks, the overlay of the tape-measured scene before and of the fitted one after, zoomed
# crops of both). Needs a built panolight and ImageMagick (convert, montage) for the crops.
#   scripts/fit_example.sh [build/firmware_app/panolight]
set -eu
cd "$(dirname "$0")/.."
P=${1:-build/firmware_app/panolight}
EX=docs/fit_example
IMG=docs/img
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
"$P" fit "$EX/points.toml" --out "$EX/fitted_scene.toml" | tee "$EX/fit_output.txt"
for s in tape_scene fitted_scene; do
  "$P" overlay --scene "$EX/$s.toml" --out "$T/$s.png"                    # full size, for the crops
  "$P" overlay --scene "$EX/$s.toml" --size 1024x512 --out "$T/${s}_small.png"
done
convert "$T/tape_scene_small.png" -quality 85 "$IMG/fit_before.jpg"
convert "$T/fitted_scene_small.png" -quality 85 "$IMG/fit_after.jpg"
# The marks on the photo (a quarter of its size): floor red, ceiling blue, window green.
marks=$(python3 - "$EX/points.toml" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
def pts(key):
    m = re.search(key + r"\s*=\s*\[(.*)\]", text)
    return [tuple(map(float, p)) for p in re.findall(r"\[([-\d.]+),\s*([-\d.]+)\]", m.group(1))] if m else []
out = []
for key, colour in (("floor_corners", "red"), ("ceiling_corners", "blue"), ("\ncorners", "lime")):
    for x, y in pts(key):
        out += ["-stroke", colour, "-fill", "none", "-strokewidth", "2", "-draw",
                f"circle {x / 4:.1f},{y / 4:.1f} {x / 4 + 6:.1f},{y / 4:.1f}"]
print("\n".join(out))
PY
)
set --
while IFS= read -r a; do set -- "$@" "$a"; done <<EOF2
$marks
EOF2
convert content/brick_room/room_equirect.jpg -resize 1024x512 "$@" -quality 85 "$IMG/fit_marks.jpg"
# Zoomed crops (2x) at a floor corner, a ceiling corner and a window corner: before, then after.
for s in tape_scene fitted_scene; do
  for c in 96x96+1488+1294 96x96+1488+754 96x96+3858+1129; do
    convert "$T/$s.png" -crop "$c" +repage -filter point -resize 200% "$T/${s}_$c.png"
  done
done
montage "$T"/tape_scene_*+*.png "$T"/fitted_scene_*+*.png -tile 3x2 -geometry +3+3 "$IMG/fit_zoom.png"
echo "fit_example: wrote $IMG/fit_marks.jpg fit_before.jpg fit_after.jpg fit_zoom.png"
