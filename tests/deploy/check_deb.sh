#!/bin/bash
# check_deb.sh BUILD_DIR WORK EXPECTED_FILE...: builds the .deb with CPack from BUILD_DIR and
# checks it as an installer would see it, in a throwaway root (dpkg-deb -x, no root needed):
#  1. everything is under /usr or /etc, nothing under /usr/local, whatever prefix the build used;
#  2. its files are exactly those of `cmake --install --prefix /usr` (the install manifest);
#  3. each EXPECTED_FILE is there (the unit, rules and sysusers where Debian puts them);
#  4. the unit runs /usr/bin/panolight with /etc/panolight/panolight.toml, which is a conffile;
#  5. the packaged binary runs from the throwaway root and finds its bundled room beside itself;
#  6. and its OpenImageIO plugin in ROOT/usr/lib/panolight/.
set -u
build=$1 work=$2
shift 2
fail() { echo "FAIL: $*"; exit 1; }
for tool in cpack dpkg-deb; do command -v $tool >/dev/null || fail "$tool not found (setup.sh installs it)"; done
rm -rf "$work" && mkdir -p "$work" || fail "cannot make $work"

cpack -G DEB -B "$work/cpack" --config "$build/CPackConfig.cmake" >"$work/cpack.log" 2>&1 ||
  { tail -n 20 "$work/cpack.log"; fail "cpack failed"; }
deb=$(ls "$work"/cpack/*.deb 2>/dev/null | head -n 1)
[ -f "$deb" ] || fail "cpack made no .deb (see $work/cpack.log)"
root="$work/root"
dpkg-deb -x "$deb" "$root" || fail "dpkg-deb -x $deb failed"
dpkg-deb -e "$deb" "$work/control" || fail "dpkg-deb -e $deb failed"

# 1. Where the files are.
(cd "$root" && find . ! -type d | sed 's|^\.||' | sort) >"$work/deb.files"
bad=$(grep -v -E '^/(usr|etc)/' "$work/deb.files")
[ -z "$bad" ] || fail "files outside /usr and /etc: $bad"
! grep -q '^/usr/local/' "$work/deb.files" || fail "files under /usr/local: $(grep '^/usr/local/' "$work/deb.files" | head -n 3)"

# 2. Against the install manifest of the same build installed with the prefix /usr.
DESTDIR="$work/usr_install" cmake --install "$build" --prefix /usr >"$work/install.log" 2>&1 ||
  { tail -n 20 "$work/install.log"; fail "cmake --install --prefix /usr failed"; }
(cd "$work/usr_install" && find . ! -type d | sed 's|^\.||' | sort) >"$work/install.files"
diff -u "$work/install.files" "$work/deb.files" >"$work/files.diff" ||
  fail "the .deb's files differ from cmake --install --prefix /usr: $(cat "$work/files.diff")"

# 3. The files the kiosk needs.
for f in "$@"; do
  [ -f "$root$f" ] || fail "missing from the .deb: $f"
done

# 4. The unit and the conffile.
unit="$root/usr/lib/systemd/system/panolight.service"
grep -qx 'ExecStart=/usr/bin/panolight run --config /etc/panolight/panolight.toml' "$unit" ||
  fail "the packaged unit does not start /usr/bin/panolight with /etc/panolight/panolight.toml: $(grep ^ExecStart= "$unit")"
grep -qx 'Documentation=file:///usr/share/doc/panolight/kiosk.md' "$unit" || fail "the unit's Documentation= is not /usr/share/doc: $(grep ^Documentation= "$unit")"
[ "$(cat "$work/control/conffiles")" = /etc/panolight/panolight.toml ] ||
  fail "conffiles is '$(cat "$work/control/conffiles")', not /etc/panolight/panolight.toml"
for s in postinst prerm postrm; do [ -x "$work/control/$s" ] || fail "no executable $s in the control archive"; done

# 5. The packaged binary, run from the throwaway root: the config's scene = "" is the bundled
#    room, found beside the executable (ROOT/usr/share/panolight), not in this source tree.
log="$work/run.log"
"$root/usr/bin/panolight" -v run --config "$root/etc/panolight/panolight.toml" --display headless --input none \
  --size 64x32 --clock fixed:30 --frames 2 >"$log" 2>&1 || { tail -n 20 "$log"; fail "the packaged panolight did not run"; }
grep -qF "bundled scene: $root/usr/share/panolight/brick_room/scene.toml" "$log" ||
  { grep -i "scene" "$log" | head -n 5; fail "the packaged panolight did not use its own bundled room"; }
# 6. The packaged binary finds the packaged OpenImageIO plugin (ROOT/usr/lib/panolight/) for a
#    file that needs it (a PNG with alpha), not this build tree's.
python3 - "$work/alpha.png" <<'PY'
import struct, sys, zlib
def chunk(kind, body):
    return struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body) & 0xffffffff)
rows = b'\0' + bytes([16, 128, 239, 200])  # one RGBA pixel, filter byte 0
ihdr = struct.pack('>IIBBBBB', 1, 1, 8, 6, 0, 0, 0)
open(sys.argv[1], 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', ihdr) + chunk(b'IDAT', zlib.compress(rows)) + chunk(b'IEND', b''))
PY
"$root/usr/bin/panolight" -v render --image "$work/alpha.png" --projection cylindrical --view 0,0,60 --size 16x16 \
  --out "$work/alpha_out.png" >"$log" 2>&1 || { tail -n 20 "$log"; fail "the packaged panolight could not render a PNG with alpha"; }
grep -qF "OpenImageIO plugin: $root/usr/lib/panolight/panolight-oiio.so" "$log" ||
  { grep -i "plugin" "$log" | head -n 5; fail "the packaged panolight did not load its own OpenImageIO plugin"; }
echo "ok: $(basename "$deb"): $(wc -l <"$work/deb.files") files under /usr and /etc, the same as cmake --install --prefix /usr"
