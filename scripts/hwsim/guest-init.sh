#!/bin/busybox sh
# guest-init.sh: PID 1 of the hwsim guest (packed as /init into the initramfs by setup.sh).
# Loads the modules listed in /etc/hwsim-modules, mounts the host's root filesystem read-only
# (virtio-9p tag "hostroot") and the host's work folder writable at the same path (tag "work",
# path from the kernel command line's hwsim_work=; tag "persist" likewise at hwsim_persist=, for
# caches), chroots into the host root, runs
# $work/job.sh (written by run-guest.sh) and hands its exit status back through
# $work/exit-status and a "HWSIM-EXIT=<n>" line on the serial console. Then powers off.
/bin/busybox --install -s /bin
export PATH=/bin

/bin/busybox mount -t proc proc /proc
/bin/busybox mount -t sysfs sysfs /sys
/bin/busybox mount -t devtmpfs devtmpfs /dev

finish() { # STATUS [WHY]: report and power off; never returns
  [ -n "$2" ] && echo "HWSIM-INIT: $2"
  echo "HWSIM-EXIT=$1"
  sync
  poweroff -f
  sleep 10
}

while read -r m; do
  insmod "/lib/modules/$m" || finish 125 "insmod $m failed"
done < /etc/hwsim-modules

work=
persist=
tree=
for arg in $(cat /proc/cmdline); do
  case "$arg" in
    hwsim_work=*) work=${arg#hwsim_work=} ;;
    hwsim_persist=*) persist=${arg#hwsim_persist=} ;;
    hwsim_tree=*) tree=${arg#hwsim_tree=} ;;
  esac
done
[ -n "$work" ] || finish 125 "no hwsim_work= on the kernel command line"

p9="trans=virtio,version=9p2000.L,msize=512000"
mount -t 9p -o "$p9,ro,cache=loose" hostroot /host || finish 125 "cannot mount the host root (9p)"
mount -t proc proc /host/proc
mount -t sysfs sysfs /host/sys
mount -t configfs configfs /host/sys/kernel/config || finish 125 "cannot mount configfs"
mount -t devtmpfs devtmpfs /host/dev
mkdir -p /host/dev/pts /host/dev/shm
mount -t devpts devpts /host/dev/pts
mount -t tmpfs tmpfs /host/dev/shm
mount -t tmpfs tmpfs /host/tmp
mount -t tmpfs tmpfs /host/run
# A source tree under /tmp or /run is hidden by the tmpfs mounts above: share it again.
case "$tree" in
  /tmp/*|/run/*)
    mkdir -p "/host$tree" 2>/dev/null
    mount -t 9p -o "$p9,ro,cache=loose" tree "/host$tree" || finish 125 "cannot mount the source tree $tree" ;;
esac
# Last, so that a work folder under /tmp or /run is not hidden by the mounts above.
mkdir -p "/host$work" 2>/dev/null
mount -t 9p -o "$p9,cache=mmap" work "/host$work" || finish 125 "cannot mount the work folder $work"
if [ -n "$persist" ]; then # caches that outlive the guest (run-guest.sh)
  mkdir -p "/host$persist" 2>/dev/null
  mount -t 9p -o "$p9,cache=mmap" persist "/host$persist" || finish 125 "cannot mount $persist"
fi
hostname hwsim

chroot /host /bin/sh -c "cd '$work' && exec /bin/bash '$work/job.sh'" < /dev/null
status=$?
echo "$status" > "/host$work/exit-status"
finish "$status"
