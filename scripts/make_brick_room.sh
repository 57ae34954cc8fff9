#!/bin/sh
# make_brick_room.sh: regenerates content/brick_room/ with POV-Ray 3.7 (Debian's `povray`):
# the inside-lit panoramas (cylindrical and equirectangular), their scene files, and the sunlit
# reference render and sun mask. See docs/content.md.
#
#   scripts/make_brick_room.sh [--out DIR] [--tiny] [--big] [--threads N]
#     --out DIR   write there instead of content/brick_room/
#     --tiny      small, quick renders (a smoke test of the generator; tests/content runs it)
#     --big       also render an 8192-wide cylindrical panorama, room_cyl_8k.jpg (tiling tests)
#
# The room, the window and the sun below must match the constants in
# content/brick_room/src/brick_room.pov; the mask step checks it (IoU against an exact
# analytic mask of these numbers) and fails if they disagree.
set -eu

here=$(cd "$(dirname "$0")/.." && pwd)
src="$here/content/brick_room/src"
out="$here/content/brick_room"
tiny=0
big=0
threads=2
while [ $# -gt 0 ]; do
  case "$1" in
    --out) [ $# -ge 2 ] || { echo "make_brick_room.sh: --out needs a folder" >&2; exit 2; }
           out=$2; shift 2 ;;
    --tiny) tiny=1; shift ;;
    --big) big=1; shift ;;
    --threads) [ $# -ge 2 ] || { echo "make_brick_room.sh: --threads needs a number" >&2; exit 2; }
               threads=$2; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "make_brick_room.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
done
command -v povray >/dev/null || { echo "make_brick_room.sh: povray not found (apt-get install povray)" >&2; exit 1; }
py=/usr/bin/python3                     # Debian's, which has python3-numpy and python3-pil
[ -x "$py" ] || py=python3
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# ---- the room (product frame; POV-Ray negates z) and the default sun
room_min="-2.0,-1.5,-2.0"
room_max="2.0,1.0,2.0"
window="-0.6,0.6,-0.5,0.6"              # x0,x1,y0,y1 on the wall z = +2 (azimuth 180: the seam)
sun_az=-170                             # the sun behind the window, 10 degrees to its left
sun_el=20
# Cylinder: rows cover y/sqrt(x^2+z^2) in [1.5, -1.5] (U = 3); H = U*W/(2 pi) for square pixels.
cam_u=3
top=1.5
bottom=-1.5
if [ $tiny = 1 ]; then
  cyl_w=256; cyl_h=122; sph_w=256; sph_h=128; ref_w=256; ref_h=122; aa="-A"; big=0
else
  cyl_w=4096; cyl_h=1956; sph_w=4096; sph_h=2048; ref_w=2048; ref_h=978; aa="+A0.1"
fi

# pov NAME W H OPTIONS...: renders brick_room.pov to $tmp/NAME.png (8-bit sRGB) and times it.
pov() {
  name=$1; w=$2; h=$3; shift 3
  t0=$(date +%s)
  povray +I"$src/brick_room.pov" +L"$src" +O"$tmp/$name.png" +W"$w" +H"$h" -D -V -GS -GR -P \
    +WT"$threads" "$@" >"$tmp/$name.log" 2>&1 || { tail -n 20 "$tmp/$name.log" >&2; \
    echo "make_brick_room.sh: povray failed for $name" >&2; exit 1; }
  echo "  $name ${w}x${h}: $(( $(date +%s) - t0 )) s"
}
# raw NAME W H OPTIONS...: 16-bit linear PPM, one ray per pixel centre (for the mask).
raw() {
  name=$1; w=$2; h=$3; shift 3
  povray +I"$src/brick_room.pov" +L"$src" +O"$tmp/$name.ppm" +W"$w" +H"$h" -D -V -GS -GR -P -A \
    +FP16 File_Gamma=1.0 +WT"$threads" "$@" >"$tmp/$name.log" 2>&1 || { tail -n 20 "$tmp/$name.log" >&2; \
    echo "make_brick_room.sh: povray failed for $name" >&2; exit 1; }
}
sunopt="Declare=SunAz=$sun_az Declare=SunEl=$sun_el"
[ $tiny = 1 ] && sunopt="$sunopt Declare=HillRes=64"
tool="$py $src/brick_room_tool.py"
geom="--room-min=$room_min --room-max=$room_max --window=$window --sun=$sun_az,$sun_el"

echo "make_brick_room.sh: rendering into $out"
# shellcheck disable=SC2086  # $aa and $sunopt are word lists on purpose
pov room_cyl "$cyl_w" "$cyl_h" $aa $sunopt Declare=CamType=0 Declare=CamU=$cam_u
# shellcheck disable=SC2086
pov room_equirect "$sph_w" "$sph_h" $aa $sunopt Declare=CamType=1
# shellcheck disable=SC2086
pov reference_sun_cyl "$cyl_w" "$cyl_h" $aa $sunopt Declare=CamType=0 Declare=CamU=$cam_u Declare=Sun=1
# shellcheck disable=SC2086
raw mask_unlit "$ref_w" "$ref_h" $sunopt Declare=CamType=0 Declare=CamU=$cam_u
# shellcheck disable=SC2086
raw mask_lit "$ref_w" "$ref_h" $sunopt Declare=CamType=0 Declare=CamU=$cam_u Declare=Sun=1
if [ $big = 1 ]; then
  # shellcheck disable=SC2086
  pov room_cyl_8k 8192 3912 $aa $sunopt Declare=CamType=0 Declare=CamU=$cam_u
fi

pairs=""
for name in room_cyl room_equirect reference_sun_cyl $( [ $big = 1 ] && echo room_cyl_8k ); do
  pairs="$pairs $tmp/$name.png $out/$name.jpg"
done
# shellcheck disable=SC2086  # $pairs is a word list (mktemp paths have no spaces)
$tool jpeg --quality 90 $pairs
# shellcheck disable=SC2086
$tool mask $geom --extent=$top,$bottom --lit "$tmp/mask_lit.ppm" --unlit "$tmp/mask_unlit.ppm" \
  --output "$out/reference_sun_mask.png"

common="Brick room, 4 x 4 m, walls 2.5 m high, eye 1.5 m above the floor at the room's centre."
# shellcheck disable=SC2086
$tool scene $geom --projection cylindrical --extent=$top,$bottom --image room_cyl.jpg \
  --size "${cyl_w}x${cyl_h}" --output "$out/scene.toml" \
  --title "panolight bundled room: brick_room, cylindrical panorama (the default scene)." \
  --comment "$common" \
  --comment "Rendered by scripts/make_brick_room.sh with POV-Ray 3.7 (content/brick_room/src/), lit" \
  --comment "only from inside: a fill light at the eye and a pendant lamp, no sun. The player adds" \
  --comment "the sun. The window (1.2 x 1.1 m) is in the wall behind the default view, at azimuth" \
  --comment "180, so it straddles the panorama's seam. The default sun shines through it onto the" \
  --comment "wall ahead (z = -2) and the floor in front of it. reference_sun_cyl.jpg is the same" \
  --comment "room with a real POV-Ray sun; reference_sun_mask.png (${ref_w}x${ref_h}, same top/bottom)" \
  --comment "marks its lit texels." \
  --comment "Cylinder: POV camera up = <0,$cam_u,0>, so top = $top, bottom = $bottom; ${cyl_w}x${cyl_h} gives" \
  --comment "square pixels at the horizon (H = U*W/(2 pi))."
# shellcheck disable=SC2086
$tool scene $geom --projection equirectangular --image room_equirect.jpg \
  --size "${sph_w}x${sph_h}" --output "$out/scene_equirect.toml" \
  --title "panolight bundled room: brick_room, equirectangular panorama (rows linear in elevation)." \
  --comment "$common" \
  --comment "Same room, window and sun as scene.toml; POV-Ray spherical camera, angle 360 180." \
  --comment "Rendered by scripts/make_brick_room.sh, lit only from inside (the player adds the sun)."

$tool check-size "$out/room_cyl.jpg:${cyl_w}x${cyl_h}" "$out/room_equirect.jpg:${sph_w}x${sph_h}" \
  "$out/reference_sun_cyl.jpg:${cyl_w}x${cyl_h}" "$out/reference_sun_mask.png:${ref_w}x${ref_h}"
echo "make_brick_room.sh: done"
