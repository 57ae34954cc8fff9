#!/bin/bash
# bad_images_cli.sh PANOLIGHT WORKDIR: `panolight render --image BAD` must exit 1 with exactly one
# line on stderr naming the file, for a missing, zero-byte, garbage, truncated and a
# 100000x100000-declaring image. The files are made here, at run time. Then the OpenImageIO plugin:
# a JPEG and a gray PNG render with the plugin made unreachable (PANOLIGHT_OIIO_PLUGIN pointing at
# nothing: they never need it); a file that needs it fails in one line naming the file and the
# plugin path, whether the plugin is missing or not a loadable library.
set -u
panolight=$1
dir=$2
mkdir -p "$dir"
: > "$dir/empty.jpg"
printf '\x89PNG\r\n\x1a\nthis is not a png at all, just garbage after the signature' > "$dir/garbage.png"
# A PNG whose IHDR (with a correct CRC) declares 100000 x 100000 RGBA.
python3 - "$dir/huge.png" <<'PY'
import struct, sys, zlib
def chunk(kind, body):
    return struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body) & 0xffffffff)
ihdr = struct.pack('>IIBBBBB', 100000, 100000, 8, 6, 0, 0, 0)
data = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', ihdr) + chunk(b'IDAT', zlib.compress(b'\0' * 64)) + chunk(b'IEND', b'')
open(sys.argv[1], 'wb').write(data)
PY
# A real JPEG (the bundled room) cut short.
head -c 40000 "$(dirname "$0")/../../content/brick_room/room_cyl.jpg" > "$dir/truncated.jpg"

fail=0
check() {
    local f=$1 want=${2:-} err rc lines
    err=$("$panolight" render --image "$f" --projection cylindrical --view 0,0,60 --size 16x16 --out "$dir/out.png" 2>&1 >/dev/null)
    rc=$?
    lines=$(printf '%s\n' "$err" | grep -c .)
    if [ "$rc" -ne 1 ] || [ "$lines" -ne 1 ] || ! printf '%s' "$err" | grep -qF "$f" ||
        { [ -n "$want" ] && ! printf '%s' "$err" | grep -qF "$want"; }; then
        echo "FAIL $f: exit $rc, stderr: $err"
        fail=1
    else
        echo "ok   $f: $err"
    fi
}
for f in missing.png empty.jpg garbage.png huge.png truncated.jpg; do check "$dir/$f"; done

content=$(cd "$(dirname "$0")/../../content/brick_room" && pwd)
printf 'not an image, no PNG or JPEG signature\n' > "$dir/other.tif"
export PANOLIGHT_OIIO_PLUGIN=$dir/no-such-plugin.so
for f in "$content/room_cyl.jpg" "$content/reference_sun_mask.png"; do
    if err=$("$panolight" render --image "$f" --projection cylindrical --view 0,0,60 --size 16x16 --out "$dir/out.png" 2>&1); then
        echo "ok   $f renders without the plugin"
    else
        echo "FAIL $f needs the plugin: $err"
        fail=1
    fi
done
check "$dir/other.tif" "$PANOLIGHT_OIIO_PLUGIN"
export PANOLIGHT_OIIO_PLUGIN=$dir/other.tif # exists, but is no shared library
check "$dir/other.tif" "$PANOLIGHT_OIIO_PLUGIN"
exit $fail
