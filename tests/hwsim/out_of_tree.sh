#!/usr/bin/env bash
# out_of_tree.sh (host side of hwsim.out_of_tree): the layout of an out-of-source build under
# /tmp (`cmake -S /tmp/x/src -B /tmp/x/build`), which the guest's tmpfs over /tmp used to hide
# (every hwsim test failed with exit 127). A folder under /tmp outside the source tree holds a
# built program and the guest script, the work folder lies inside it as CTest's does; with
# run-guest.sh --share the guest runs the program from there, writes into the work folder, and
# cannot write into the shared folder (read-only).
# Needs HWSIM_KMS_PROBE (any built program would do: it prints its usage and exits 2).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
prog=${HWSIM_KMS_PROBE:?}
tmp=$(mktemp -d /tmp/hwsim-oot.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
build="$tmp/build"
work="$build/tests/hwsim/hwsim-work/out_of_tree"
mkdir -p "$build/bin" "$work"
cp "$prog" "$build/bin/"
cat > "$build/bin/guest.sh" <<GUEST
#!/bin/bash
status=0
"$build/bin/$(basename "$prog")" > "\$HWSIM_WORK/usage.txt" 2>&1 || status=\$?
echo "program exit \$status" > "\$HWSIM_WORK/result.txt"
if touch "$build/bin/written-by-guest" 2>/dev/null; then echo "shared folder writable" >> "\$HWSIM_WORK/result.txt"; fi
exit 0
GUEST
chmod +x "$build/bin/guest.sh"
"$root/scripts/hwsim/run-guest.sh" --timeout 120 --work "$work" --share "$build" "$build/bin/guest.sh"
result=$(cat "$work/result.txt")
echo "out_of_tree: guest says: $result; $(head -n 1 "$work/usage.txt")"
[ "$result" = "program exit 2" ] || { echo "FAIL: expected the program's usage exit 2 and a read-only share" >&2; exit 1; }
grep -q "^usage: " "$work/usage.txt" || { echo "FAIL: the program printed no usage" >&2; exit 1; }
[ ! -e "$build/bin/written-by-guest" ] || { echo "FAIL: the guest wrote into the shared folder" >&2; exit 1; }
echo "out_of_tree: PASS"
