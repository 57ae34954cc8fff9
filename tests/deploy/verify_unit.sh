#!/bin/bash
# verify_unit.sh UNIT EXPECTED_EXEC WORKDIR: checks the generated panolight.service.
#  1. its ExecStart runs EXPECTED_EXEC (the installed binary) with the installed config;
#  2. `systemd-analyze verify` reports nothing at all (it exits 0 even on unknown keys and bad
#     values, so any output is a failure). ExecStart is pointed at a stub, because verify also
#     checks that the binary exists and the real one is not installed on the build machine;
#  3. `systemd-analyze security --offline` rates the hardening at 2.0 ("OK") or better.
# Exits 77 (CTest: skipped) only when systemd-analyze is missing.
set -u
unit=$1 expected_exec=$2 work=$3
if ! command -v systemd-analyze >/dev/null 2>&1; then
    echo "SKIP: systemd-analyze not found (apt-get install systemd)"
    exit 77
fi
fail() { echo "FAIL: $*"; exit 1; }
[ -f "$unit" ] || fail "$unit does not exist"
exec_line=$(grep '^ExecStart=' "$unit") || fail "$unit has no ExecStart="
[[ "$exec_line" == "ExecStart=$expected_exec run --config "* ]] || fail "$unit: '$exec_line' does not run $expected_exec run --config ..."
for key in Type=notify WatchdogSec= "ExecReload=/bin/kill -HUP" Restart=on-failure User=panolight ProtectSystem=strict NoNewPrivileges=yes \
           "RestrictAddressFamilies=AF_UNIX AF_NETLINK" IPAddressDeny=any DevicePolicy=closed "DeviceAllow=char-drm rw" \
           "Environment=GLIBC_TUNABLES=glibc.malloc.hugetlb=1"; do
    grep -q "^$key" "$unit" || fail "$unit: no line starting with '$key'"
done

rm -rf "$work" && mkdir -p "$work" || fail "cannot make $work"
stub="$work/panolight-stub"
printf '#!/bin/sh\nexit 0\n' > "$stub" && chmod +x "$stub"
sed "s|^ExecStart=$expected_exec |ExecStart=$stub |" "$unit" > "$work/panolight.service"
out=$(systemd-analyze verify --man=no "$work/panolight.service" 2>&1)
rc=$?
[ $rc -eq 0 ] || fail "systemd-analyze verify exited $rc: $out"
[ -z "$out" ] || fail "systemd-analyze verify reported: $out"

sec=$(systemd-analyze security --offline=yes --man=no --threshold=20 "$work/panolight.service" 2>&1)
rc=$?
level=$(echo "$sec" | grep 'Overall exposure level' | sed 's/.*: //')
[ $rc -eq 0 ] || fail "hardening exposure above 2.0: $level"
echo "ok: verify clean, exposure $level"
