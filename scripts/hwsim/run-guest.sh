#!/usr/bin/env bash
# run-guest.sh: boots the hwsim guest (Debian's kernel under QEMU/TCG, image from setup.sh) and
# runs one command inside it, chrooted into this machine's root filesystem, so the guest runs
# the freshly built binaries with the host's libraries. Exits with the command's exit status.
#
# Usage: scripts/hwsim/run-guest.sh [--timeout SEC] [--work DIR] [--verbose] [--share DIR]...
#                                    [--qemu-arg ARG]... [--qmp] COMMAND [ARGS...]
#   COMMAND runs in the current directory with the current PATH. Environment variables named
#   HWSIM_* and PANOLIGHT_* are passed through; HWSIM_WORK names the work folder, the only
#   writable host folder inside the guest (default: a fresh temporary folder, kept on failure).
#   The guest's console goes to $HWSIM_WORK/console.log and, with --verbose or on failure, to
#   stderr. Exit status 124: the guest did not finish within --timeout (default 120 s).
#   --share DIR: DIR (a build folder outside the source tree, say) is visible read-only at its
#   own path even under /tmp or /run, which the guest covers with tmpfs. --qemu-arg ARG: one more
#   QEMU argument (a display device: --qemu-arg -device --qemu-arg bochs-display). --qmp: a QMP
#   socket ($HWSIM_WORK/qmp.sock) and a host-side helper that takes screendumps the guest asks
#   for (guest-lib.sh: hwsim_screendump). PANOLIGHT_HWSIM_CPU overrides QEMU's -cpu model, PANOLIGHT_HWSIM_SMP its -smp 1.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
cache_root=${PANOLIGHT_HWSIM_CACHE:-${XDG_CACHE_HOME:-/var/cache}/panolight-hwsim}
timeout_s=120
work=
verbose=0
shares=()
extra_qemu=()
qmp=0
while [ $# -gt 0 ]; do
  case "$1" in
    --timeout) timeout_s=$2; shift ;;
    --work) work=$2; shift ;;
    --verbose|-v) verbose=1 ;;
    --share) d=$(cd "$2" 2>/dev/null && pwd -P) || { echo "run-guest.sh: --share $2: no such folder" >&2; exit 2; }
             shares+=("$d"); shift ;;
    --qemu-arg) extra_qemu+=("$2"); shift ;;
    --qmp) qmp=1 ;;
    -h|--help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --) shift; break ;;
    -*) echo "run-guest.sh: unknown option '$1' (try --help)" >&2; exit 2 ;;
    *) break ;;
  esac
  shift
done
[ $# -gt 0 ] || { echo "run-guest.sh: no command given (try --help)" >&2; exit 2; }

image="$cache_root/current"
if ! [ -s "$image/vmlinux" ] || ! [ -s "$image/initramfs.cpio" ] || ! [ -f "$image/ready" ]; then
  echo "run-guest.sh: error: no guest image in $image (run scripts/hwsim/setup.sh first)" >&2
  exit 1
fi
command -v qemu-system-x86_64 >/dev/null ||
  { echo "run-guest.sh: error: qemu-system-x86_64 missing (run scripts/hwsim/setup.sh)" >&2; exit 1; }

keep_work=1
if [ -z "$work" ]; then
  work=$(mktemp -d "${TMPDIR:-/tmp}/hwsim.XXXXXX")
  keep_work=0
fi
mkdir -p "$work"
work=$(cd "$work" && pwd -P)
case "$work$cache_root$(cd "$(dirname "$0")/../.." && pwd -P)${shares[*]:-}" in *[[:space:]\'\"]*)
  echo "run-guest.sh: error: '$work' and '$cache_root' must not contain spaces or quotes" >&2; exit 2 ;;
esac
rm -f "$work/exit-status" "$work/console.log" "$work/qmp.sock" "$work"/hwsim-host-*
# A writable folder that outlives the guest: Mesa's shader cache. llvmpipe compiling its shaders
# under TCG takes ~15 s of the player's first frame; from the cache it is a fraction of that.
persist="$cache_root/persist"
mkdir -p "$persist/mesa-shader-cache"

# The source tree (with its build folder): the guest mounts tmpfs over /tmp and /run, so a tree
# that lives there (a CI clone under /tmp, say) is shared again on top, read-only.
tree=$(cd "$(dirname "$0")/../.." && pwd -P)

# The job: the same directory, PATH and HWSIM_*/PANOLIGHT_* variables as here.
{
  echo '#!/bin/bash'
  echo "# written by run-guest.sh: the command to run inside the hwsim guest"
  printf 'export PATH=%q\n' "$PATH"
  printf 'export HOME=/tmp TMPDIR=/tmp HWSIM_GUEST=1 HWSIM_WORK=%q\n' "$work"
  printf 'export MESA_SHADER_CACHE_DIR=%q\n' "$persist/mesa-shader-cache"
  # The image's own module tree (all of Debian's modules, depmod'ed): tests that need a driver
  # load it themselves (guest-lib.sh: hwsim_modprobe).
  printf 'export HWSIM_KMOD_ROOT=%q\n' "$(readlink -f "$image")/root"
  # --share: guest-init.sh mounted tmpfs over /tmp and /run; a shared folder there is mounted
  # again on top (read-only). The work folder (and the cache) if inside it are moved aside first
  # and back on top after (mount(8) refuses to mount the same 9p tag twice on one path).
  i=0
  for dir in ${shares[@]+"${shares[@]}"}; do
    case "$dir" in
      /tmp|/tmp/*|/run|/run/*)
        inner=()
        for p in "$work" "$persist"; do case "$p/" in "$dir"/*) inner+=("$p") ;; esac; done
        k=0
        for p in ${inner[@]+"${inner[@]}"}; do
          printf 'mkdir -p /run/hwsim-aside%d && mount --move %q /run/hwsim-aside%d || exit 125\n' "$k" "$p" "$k"
          k=$((k + 1))
        done
        printf 'mkdir -p %q 2>/dev/null; mount -t 9p -o trans=virtio,version=9p2000.L,msize=512000,ro,cache=loose share%d %q || { echo "job.sh: cannot mount the shared folder %q" >&2; exit 125; }\n' \
          "$dir" "$i" "$dir" "$dir"
        k=0
        for p in ${inner[@]+"${inner[@]}"}; do
          printf 'mount --move /run/hwsim-aside%d %q || { echo "job.sh: %q is not a folder in %q" >&2; exit 125; }\n' \
            "$k" "$p" "$p" "$dir"
          k=$((k + 1))
        done ;;
    esac
    i=$((i + 1))
  done
  while IFS='=' read -r name _; do
    case "$name" in HWSIM_WORK|HWSIM_GUEST) ;; HWSIM_*|PANOLIGHT_*) printf 'export %s=%q\n' "$name" "${!name}" ;; esac
  done < <(env)
  printf 'cd %q || exit 126\n' "$(pwd -P)"
  printf 'exec'; printf ' %q' "$@"; printf '\n'
} > "$work/job.sh"

# The emulated CPU: QEMU 7.2's TCG is the first with AVX/AVX2, and llvmpipe's JIT code crashed
# on it; without AVX, llvmpipe and glibc take their SSE paths.
default_cpu=max,-avx,-avx2,-fma,-f16c,-avx512f
qemu=(qemu-system-x86_64
  -machine pc,accel=tcg -cpu "${PANOLIGHT_HWSIM_CPU:-$default_cpu}" -smp "${PANOLIGHT_HWSIM_SMP:-1}" -m 1G
  -nodefaults -no-user-config -display none -serial stdio -no-reboot
  -kernel "$image/vmlinux" -initrd "$image/initramfs.cpio"
  -append "console=ttyS0 quiet loglevel=3 panic=-1 mitigations=off no_timer_check nowatchdog hwsim_work=$work hwsim_persist=$persist hwsim_tree=$tree"
  -fsdev local,id=hostroot,path=/,security_model=none,readonly=on,multidevs=remap
  -device virtio-9p-pci,fsdev=hostroot,mount_tag=hostroot
  -fsdev local,id=tree,path="$tree",security_model=none,readonly=on,multidevs=remap
  -device virtio-9p-pci,fsdev=tree,mount_tag=tree
  -fsdev local,id=work,path="$work",security_model=none,multidevs=remap
  -device virtio-9p-pci,fsdev=work,mount_tag=work
  -fsdev local,id=persist,path="$persist",security_model=none,multidevs=remap
  -device virtio-9p-pci,fsdev=persist,mount_tag=persist)
i=0
for dir in ${shares[@]+"${shares[@]}"}; do
  qemu+=(-fsdev "local,id=share$i,path=$dir,security_model=none,readonly=on,multidevs=remap"
         -device "virtio-9p-pci,fsdev=share$i,mount_tag=share$i")
  i=$((i + 1))
done
if [ "$qmp" = 1 ]; then
  qemu+=(-qmp "unix:$work/qmp.sock,server=on,wait=off")
fi
qemu+=(${extra_qemu[@]+"${extra_qemu[@]}"})

t0=$(date +%s.%N)
helper_pid=
if [ "$qmp" = 1 ]; then
  # Serves the guest's requests ($work/hwsim-host-req.*) over QMP until QEMU is gone.
  python3 "$here/qmp_helper.py" "$work" &
  helper_pid=$!
fi
set +e
if [ "$verbose" = 1 ]; then
  timeout -k 5 "$timeout_s" "${qemu[@]}" < /dev/null 2>&1 | tee "$work/console.log" >&2
  qemu_status=${PIPESTATUS[0]}
else
  timeout -k 5 "$timeout_s" "${qemu[@]}" < /dev/null > "$work/console.log" 2>&1
  qemu_status=$?
fi
set -e
if [ -n "$helper_pid" ]; then kill "$helper_pid" 2>/dev/null; wait "$helper_pid" 2>/dev/null || true; fi
t1=$(date +%s.%N)
wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')

if [ -f "$work/exit-status" ]; then
  status=$(cat "$work/exit-status")
elif [ "$qemu_status" = 124 ] || [ "$qemu_status" = 137 ]; then
  echo "run-guest.sh: error: the guest did not finish within ${timeout_s} s" >&2
  status=124
else
  status=$(sed -n 's/^HWSIM-EXIT=\([0-9]*\).*/\1/p' "$work/console.log" | tail -1)
  [ -n "$status" ] || status=125
  echo "run-guest.sh: error: the guest stopped without an exit status (qemu status $qemu_status)" >&2
fi
echo "run-guest.sh: guest finished in $wall s with status $status (console: $work/console.log)" >&2
if [ "$status" != 0 ] && [ "$verbose" = 0 ]; then
  echo "---- guest console (last 60 lines) ----" >&2
  tail -n 60 "$work/console.log" >&2
  keep_work=1
fi
[ "$keep_work" = 1 ] || rm -rf "$work"
exit "$status"
