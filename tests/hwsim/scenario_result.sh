#!/usr/bin/env bash
# scenario_result.sh WORK SCENARIO: one hwsim.kms_* or hwsim.evdev_* test's verdict, read from the
# shared guest run that its CTest fixture made (scenarios_host.sh --record): prints the scenario's
# log, exits with its result.
set -uo pipefail
dir=${1:?work folder}/${2:?scenario}
[ -f "$dir/result" ] || { echo "FAIL: no verdict for scenario $2 in $dir (did its fixture, scenarios_host.sh --record, run?)"; exit 1; }
cat "$dir/result.log"
exit "$(cat "$dir/result")"
