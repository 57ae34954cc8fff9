#!/usr/bin/env bash
# gpio_edges.sh (hwsim guest; stand-in for the app): proves that quadrature edges written to a
# gpio-sim chip reach user space through the GPIO character device exactly: libgpiod's gpiomon
# records every edge of ENC_A, ENC_B and ENC_SW with its kernel timestamp while
# hwsim_gpio_driver turns the encoder; the edges, merged in timestamp order, are decoded here
# and must give every detent in the right direction, with and without contact bounce, and
# every button edge. Needs HWSIM_LIB and HWSIM_GPIO_DRIVER (tests/hwsim/CMakeLists.txt).
set -euo pipefail
. "${HWSIM_LIB:?}"
drv=${HWSIM_GPIO_DRIVER:?}
work=${HWSIM_WORK:-/tmp}
label=panolight-sim

hwsim_gpio_sim_create "$label" ENC_A ENC_B ENC_SW
"$drv" --label "$label" rest > /dev/null # A=B=1 (rest 11), button released (high)

# gpiomon writes to tmpfs: a line-buffered write per edge over 9p is slow enough under load that
# gpiomon falls behind and the 16-event kernel queue overflows. Copied to the work folder at exit.
edges=/tmp/gpio-edges.txt
gpiomon -b -F '%o %e %s %n' "$label" 0 1 2 > "$edges" &
monitor=$!
trap 'kill "$monitor" 2>/dev/null || true; cp "$edges" "$work/edges.txt" 2>/dev/null || true' EXIT
hwsim_wait_line_used "$label" ENC_A 10

total_edges=0
# drive ARGS...: one driver run; adds its edge count to total_edges
drive() {
  local out
  out=$("$drv" --label "$label" "$@") || hwsim_fail "hwsim_gpio_driver $* failed"
  total_edges=$(( total_edges + $(echo "$out" | sed -n 's/.*edges=\([0-9]*\).*/\1/p') ))
}

# settle: wait until gpiomon has written total_edges lines (2 s at most)
settle() {
  local i
  for i in $(seq 1 40); do
    [ "$(wc -l < "$edges")" -ge "$total_edges" ] && return 0
    sleep 0.05
  done
  hwsim_fail "gpiomon saw $(wc -l < "$edges") edges, the driver wrote $total_edges"
}

# decode: prints "<detents> <invalid> <sw_falling> <sw_rising>" from the edges so far, merged
# in timestamp order. Quadrature order (A<<1|B): 00 10 11 01 is clockwise; rest state 11.
decode() {
  sort -k3,3n -k4,4n "$edges" | awk '
    BEGIN { a = 1; b = 1; idx[0] = 0; idx[2] = 1; idx[3] = 2; idx[1] = 3; pos = 0 }
    {
      if ($1 == 2) { if ($2 == 0) swf++; else swr++; next }
      old = idx[a * 2 + b]
      if ($1 == 0) a = $2; else b = $2
      d = (idx[a * 2 + b] - old + 4) % 4
      if (d == 1) pos++; else if (d == 3) pos--; else if (d == 2) invalid++
    }
    END { printf "%d %d %d %d\n", pos / 4, invalid + 0, swf + 0, swr + 0 }'
}

expect() { # DETENTS SW_FALLING SW_RISING WHAT
  settle
  local got
  got=$(decode)
  read -r detents invalid swf swr <<< "$got"
  [ "$invalid" = 0 ] || hwsim_fail "$4: $invalid invalid quadrature transitions"
  [ "$detents" = "$1" ] || hwsim_fail "$4: decoded $detents detents, expected $1"
  [ "$swf" -ge "$2" ] && [ "$swr" -ge "$3" ] || hwsim_fail "$4: button edges $swf/$swr, expected $2/$3"
  hwsim_note "ok: $4 (detents $detents, edges $total_edges)"
}

drive --edge-us 80 turn 10
expect 10 0 0 "10 detents clockwise"
drive --edge-us 80 turn -7
expect 3 0 0 "7 detents counter-clockwise"
drive --edge-us 80 click
expect 3 1 1 "a click"
drive --edge-us 60 --bounce 3 --seed 7 --detent-ms 20 turn 24 turn -30
expect -3 1 1 "24 + 30 detents with contact bounce"
drive --edge-us 60 --bounce 2 --seed 9 press wait 50 release
expect -3 2 2 "a bouncing click"
[ "$(wc -l < "$edges")" = "$total_edges" ] ||
  hwsim_fail "gpiomon saw $(wc -l < "$edges") edges, the driver wrote $total_edges (extra edges)"
echo "gpio_edges: PASS ($total_edges edges)"
