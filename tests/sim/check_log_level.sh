#!/bin/sh
# check_log_level.sh PANOLIGHT WORKDIR: the config's [log] level applies to `run`, and -v on the
# command line wins over it.
set -u
bin=$1; work=$2
mkdir -p "$work" || exit 1
scene=$(dirname "$0")/../../content/brick_room/scene.toml
printf 'scene = "%s"\n[display]\nbackend = "headless"\n[log]\nlevel = "warn"\n' "$(realpath "$scene")" > "$work/warn.toml"
out=$("$bin" run --config "$work/warn.toml" --frames 2 --input mock:/dev/null 2>&1) || { echo "FAIL: run exited non-zero: $out"; exit 1; }
if echo "$out" | grep -q 'panolight: info:'; then echo "FAIL: [log] level = warn still printed info lines:"; echo "$out"; exit 1; fi
out=$("$bin" -v run --config "$work/warn.toml" --frames 2 --input mock:/dev/null 2>&1) || { echo "FAIL: -v run exited non-zero"; exit 1; }
echo "$out" | grep -q 'panolight: debug:' || { echo "FAIL: -v did not win over [log] level = warn:"; echo "$out"; exit 1; }
echo "ok: [log] level applied, -v wins"
