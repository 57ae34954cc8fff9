# guest-lib.sh: shell helpers for the hwsim test scripts (sourced, bash). They run inside the
# hwsim guest (run-guest.sh) or on a real board with gpio-sim / uhid (docs/hwsim.md).
#   hwsim_gpio_sim_create LABEL NAME...   a gpio-sim chip through configfs, one line per NAME
#   hwsim_gpio_sim_remove LABEL
#   hwsim_wait_line_used LABEL NAME SEC   until some process has requested line NAME
#   hwsim_fail MESSAGE                    print "FAIL: MESSAGE" and exit 1

hwsim_fail() { echo "FAIL: $*" >&2; exit 1; }
hwsim_note() { echo "hwsim: $*" >&2; }

hwsim_configfs=/sys/kernel/config/gpio-sim

hwsim_gpio_sim_create() { # LABEL NAME...: one bank, lines 0..n-1 named in order, pulled down
  local label=$1; shift
  local dev="$hwsim_configfs/$label" i=0 name
  [ -d "$hwsim_configfs" ] ||
    hwsim_fail "no $hwsim_configfs (gpio-sim module not loaded or configfs not mounted)"
  [ -d "$dev" ] && hwsim_gpio_sim_remove "$label"
  mkdir "$dev" "$dev/bank0" || hwsim_fail "cannot create $dev"
  echo "$label" > "$dev/bank0/label"
  echo "$#" > "$dev/bank0/num_lines"
  for name in "$@"; do
    mkdir "$dev/bank0/line$i"
    echo "$name" > "$dev/bank0/line$i/name"
    i=$((i + 1))
  done
  echo 1 > "$dev/live" || hwsim_fail "gpio-sim refused to bring $label live"
  hwsim_note "gpio-sim chip $label: $(cat "$dev/dev_name")/$(cat "$dev/bank0/chip_name") lines $*"
}

hwsim_gpio_sim_remove() { # LABEL
  local dev="$hwsim_configfs/$1" l
  [ -d "$dev" ] || return 0
  echo 0 > "$dev/live" 2>/dev/null || true
  for l in "$dev"/bank*/line*; do [ -d "$l" ] && rmdir "$l"; done
  for l in "$dev"/bank*; do [ -d "$l" ] && rmdir "$l"; done
  rmdir "$dev"
}

hwsim_wait_line_used() { # LABEL NAME SECONDS: wait until gpioinfo shows NAME as "used"
  local label=$1 name=$2 deadline=$(( $(date +%s) + $3 ))
  while [ "$(date +%s)" -le "$deadline" ]; do
    gpioinfo "$label" 2>/dev/null | grep -F "\"$name\"" | grep -q '\[used' && return 0
    sleep 0.05
  done
  hwsim_fail "line $name of $label not requested by anyone within $3 s"
}
