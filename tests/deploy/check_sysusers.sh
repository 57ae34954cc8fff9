#!/bin/bash
# check_sysusers.sh SYSUSERS_FILE WORKDIR: applies the sysusers.d file to an empty root with
# systemd-sysusers --root and checks the result: a system user panolight with no login shell,
# member of video and render (/dev/dri), gpio (/dev/gpiochip*), and not of input or plugdev.
# Exits 77 (CTest: skipped) only when systemd-sysusers is missing.
set -u
conf=$1 root=$2
command -v systemd-sysusers >/dev/null 2>&1 || { echo "SKIP: systemd-sysusers not found (apt-get install systemd)"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$root" && mkdir -p "$root/etc" || fail "cannot make $root"
out=$(systemd-sysusers --root="$root" "$conf" 2>&1) || fail "systemd-sysusers: $out"
grep -q '^panolight:x:[0-9]*:[0-9]*:[^:]*:/var/lib/panolight:/usr/sbin/nologin$' "$root/etc/passwd" ||
    fail "no panolight system user with nologin in: $(cat "$root/etc/passwd")"
uid=$(grep '^panolight:' "$root/etc/passwd" | cut -d: -f3)
[ "$uid" -lt 1000 ] || fail "panolight is not a system user (uid $uid)"
for g in video render gpio; do
    grep -Eq "^$g:x:[0-9]+:(.*,)?panolight(,.*)?$" "$root/etc/group" || fail "panolight is not in group $g"
done
for g in input plugdev; do
    ! grep -Eq "^$g:x:[0-9]+:(.*,)?panolight(,.*)?$" "$root/etc/group" || fail "panolight must not be in group $g"
done
echo "ok: user panolight (uid $uid) in video, render, gpio"
