#!/usr/bin/env bash
# setup.sh: prepares the hardware-simulation lane (docs/hwsim.md): installs QEMU and busybox from
# Debian, fetches the Debian kernel that linux-image-amd64 currently depends on together with its
# headers and source, builds gpio-sim.ko and irq_sim.ko out of tree (Debian does not enable
# CONFIG_GPIO_SIM), extracts the uncompressed vmlinux and packs an initramfs for the guest.
#
# Everything is cached under $PANOLIGHT_HWSIM_CACHE (default ${XDG_CACHE_HOME:-/var/cache}/
# panolight-hwsim), one folder per kernel package version; a second run only checks and exits.
# Any missing piece is an error with a message saying what and why: this never skips silently.
#
# Usage: scripts/hwsim/setup.sh [--force] [--check]
#   --force  rebuild the guest image even if the cache looks complete
#   --check  install and fetch nothing: exit 0 if a complete image is cached, 1 otherwise
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
cache_root=${PANOLIGHT_HWSIM_CACHE:-${XDG_CACHE_HOME:-/var/cache}/panolight-hwsim}
force=0
check_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --force) force=1 ;;
    --check) check_only=1 ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "hwsim setup: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done

die() { echo "hwsim setup: error: $*" >&2; exit 1; }
say() { echo "hwsim setup: $*"; }
t_start=$(date +%s.%N)
elapsed() { awk -v a="$t_start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive

# The guest's initramfs recipe: a change to these files invalidates the cached image.
recipe_files=("$here/setup.sh" "$here/guest-init.sh")
recipe_hash=$(cat "${recipe_files[@]}" | sha256sum | cut -c1-16)

image_ready() { # DIR -> 0 if DIR holds a complete image built by this recipe
  [ -f "$1/ready" ] && [ "$(cat "$1/ready")" = "$recipe_hash" ] &&
    [ -s "$1/vmlinux" ] && [ -s "$1/initramfs.cpio" ]
}

if [ "$check_only" = 1 ]; then
  if [ -L "$cache_root/current" ] && image_ready "$cache_root/current"; then
    say "image ready: $(readlink -f "$cache_root/current")"
    exit 0
  fi
  echo "hwsim setup: no complete guest image under $cache_root (run scripts/hwsim/setup.sh)" >&2
  exit 1
fi

# --- 1. Host tools from Debian -------------------------------------------------------------
# qemu-system-x86: the emulator; busybox-static: the guest's /init and tools; cpio: packs the
# initramfs; kmod: depmod for the module list; xz-utils/binutils: extract-vmlinux and
# linux-source; gcc-12/make/libc6-dev: the out-of-tree module build (Debian's kernel is built with
# gcc-12); gpiod: gpioinfo/gpiomon used inside the guest; python3: the trace checks.
packages=(qemu-system-x86 busybox-static cpio kmod xz-utils binutils gcc-12 make libc6-dev
          gpiod python3)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing ${missing[*]}"
  if ! $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null; then
    $SUDO apt-get update -qq || die "apt-get update failed (no Debian mirror reachable?)"
    $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" ||
      die "apt-get install ${missing[*]} failed"
  fi
fi
for tool in qemu-system-x86_64 busybox cpio depmod xz make gcc-12; do
  command -v "$tool" >/dev/null || die "'$tool' not found after installing ${packages[*]}"
done
busybox_bin=/bin/busybox
[ -x "$busybox_bin" ] && ! readelf -l "$busybox_bin" 2>/dev/null | grep -q 'program interpreter' ||
  die "$busybox_bin is not the static busybox (package busybox-static)"

# --- 2. Which kernel ------------------------------------------------------------------------
kernel_image_pkg() { apt-cache depends linux-image-amd64 2>/dev/null |
                       awk '$1 == "Depends:" && $2 ~ /^linux-image-/ { print $2; exit }'; }
kpkg=${PANOLIGHT_HWSIM_KERNEL_PKG:-$(kernel_image_pkg)}
if [ -z "$kpkg" ]; then
  $SUDO apt-get update -qq || true
  kpkg=$(kernel_image_pkg)
fi
if [ -z "$kpkg" ]; then
  # No package lists: a complete cached image is still good enough to run the lane.
  if [ -L "$cache_root/current" ] && image_ready "$cache_root/current"; then
    say "apt-cache cannot resolve linux-image-amd64; using cached $(readlink -f "$cache_root/current")"
    exit 0
  fi
  die "apt-cache cannot resolve linux-image-amd64's kernel (apt-get update?) and nothing is cached"
fi
kver=${kpkg#linux-image-}                                  # e.g. 6.1.0-58-amd64
kpkgver=$(apt-cache show "$kpkg" 2>/dev/null | awk '/^Version:/ { print $2; exit }')
[ -n "$kpkgver" ] || die "apt-cache show $kpkg gives no version"
series=$(echo "$kver" | sed -E 's/^([0-9]+\.[0-9]+)\..*/\1/') # e.g. 6.1
abi=${kver%-*}                                              # e.g. 6.1.0-58
work="$cache_root/$kver-$kpkgver"
mkdir -p "$work"

if [ "$force" = 0 ] && image_ready "$work"; then
  ln -sfn "$(basename "$work")" "$cache_root/current"
  say "guest image up to date: $work ($(elapsed) s)"
  exit 0
fi
say "building the guest image for $kpkg $kpkgver in $work"
rm -f "$work/ready"

# --- 3. Fetch the kernel, headers and source packages (apt-get download: no install hooks) ---
hdr_pkg="linux-headers-$kver"
hdr_common=$(apt-cache depends "$hdr_pkg" 2>/dev/null |
               awk '$1 == "Depends:" && $2 ~ /^linux-headers-.*-common/ { print $2; exit }')
[ -n "$hdr_common" ] || hdr_common="linux-headers-$abi-common"
want_debs=("$kpkg=$kpkgver" "$hdr_pkg=$kpkgver" "$hdr_common=$kpkgver"
           "linux-kbuild-$series=$kpkgver" "linux-source-$series=$kpkgver")
mkdir -p "$work/debs"
for spec in "${want_debs[@]}"; do
  name=${spec%%=*}
  if ! ls "$work/debs/${name}_"*.deb >/dev/null 2>&1; then
    say "downloading $spec"
    (cd "$work/debs" && apt-get download -qq -o APT::Sandbox::User=root "$spec") ||
      die "apt-get download $spec failed (package gone from the archive? run apt-get update)"
  fi
done
deb() { ls "$work/debs/${1}_"*.deb | head -1; }

# --- 4. Unpack image and headers into a private root; fix the headers' absolute include ------
root="$work/root"
if [ ! -f "$work/unpacked" ]; then
  rm -rf "$root"
  mkdir -p "$root"
  for name in "$kpkg" "$hdr_pkg" "$hdr_common" "linux-kbuild-$series"; do
    dpkg-deb -x "$(deb "$name")" "$root" || die "dpkg-deb -x $(deb "$name") failed"
  done
  touch "$work/unpacked"
fi
kdir="$root/usr/src/linux-headers-$kver"
[ -f "$kdir/Makefile" ] || die "no $kdir/Makefile in $hdr_pkg"
# Debian's headers Makefile includes /usr/src/linux-headers-*-common by absolute path.
sed -i "s#^include /usr/src/#include $root/usr/src/#" "$kdir/Makefile"
kconfig="$root/boot/config-$kver"
[ -f "$kconfig" ] || die "no $kconfig in $kpkg"
for opt in CONFIG_CONFIGFS_FS CONFIG_UHID CONFIG_HID_GENERIC CONFIG_HIDRAW CONFIG_9P_FS \
           CONFIG_NET_9P_VIRTIO CONFIG_VIRTIO_PCI CONFIG_GPIO_CDEV CONFIG_DEVTMPFS CONFIG_PVH; do
  grep -Eq "^$opt=(y|m)" "$kconfig" || die "$kpkg lacks $opt (needed by the guest)"
done

# --- 5. gpio-sim.ko and irq_sim.ko out of tree from linux-source ------------------------------
src="$work/src"
srcfiles=(drivers/gpio/gpio-sim.c drivers/gpio/gpiolib.h kernel/irq/irq_sim.c scripts/extract-vmlinux)
if [ ! -f "$work/src.extracted" ]; then
  rm -rf "$src"
  mkdir -p "$src"
  say "extracting ${srcfiles[*]} from linux-source-$series (about 15 s)"
  members=()
  for f in "${srcfiles[@]}"; do members+=("linux-source-$series/$f"); done
  dpkg-deb --fsys-tarfile "$(deb "linux-source-$series")" |
    tar -xO "./usr/src/linux-source-$series.tar.xz" | xz -dc |
    tar -x -C "$src" --strip-components=1 "${members[@]}" ||
    die "could not extract ${srcfiles[*]} from linux-source-$series"
  touch "$work/src.extracted"
fi
for f in "${srcfiles[@]}"; do [ -s "$src/$f" ] || die "linux-source-$series has no $f"; done

mod="$work/modbuild"
rm -rf "$mod"
mkdir -p "$mod"
cp "$src/drivers/gpio/gpio-sim.c" "$src/drivers/gpio/gpiolib.h" "$src/kernel/irq/irq_sim.c" "$mod/"
# irq_sim.c is meant to be built in: irq_to_desc() is not exported to modules, and it has no
# MODULE_LICENSE (without one the GPL-only irq symbols it needs would not resolve).
grep -q 'handle_simple_irq(irq_to_desc(irqnum))' "$mod/irq_sim.c" ||
  die "irq_sim.c of linux-source-$series changed: patch 'handle_simple_irq(irq_to_desc(irqnum))' no longer applies"
sed -i 's/handle_simple_irq(irq_to_desc(irqnum))/generic_handle_irq(irqnum)/' "$mod/irq_sim.c"
grep -q MODULE_LICENSE "$mod/irq_sim.c" ||
  printf '\n#include <linux/module.h>\nMODULE_LICENSE("GPL");\nMODULE_DESCRIPTION("irq_sim built out of tree for panolight hwsim");\n' >> "$mod/irq_sim.c"
echo 'obj-m := irq_sim.o gpio-sim.o' > "$mod/Kbuild"
say "building gpio-sim.ko and irq_sim.ko against $hdr_pkg"
if ! make -s -C "$kdir" M="$mod" CC=gcc-12 modules > "$mod/build.log" 2>&1; then
  cat "$mod/build.log" >&2
  die "out-of-tree build of gpio-sim/irq_sim failed (log above)"
fi
for ko in gpio-sim.ko irq_sim.ko; do [ -s "$mod/$ko" ] || die "module build made no $ko"; done
moddir="$root/lib/modules/$kver"
mkdir -p "$moddir/extra"
cp "$mod/gpio-sim.ko" "$mod/irq_sim.ko" "$moddir/extra/"
depmod -b "$root" "$kver" || die "depmod -b $root $kver failed"

# --- 6. The uncompressed vmlinux (QEMU boots it directly through its PVH note) ----------------
if [ ! -s "$work/vmlinux" ]; then
  sh "$src/scripts/extract-vmlinux" "$root/boot/vmlinuz-$kver" > "$work/vmlinux.tmp" ||
    die "extract-vmlinux could not unpack $root/boot/vmlinuz-$kver"
  mv "$work/vmlinux.tmp" "$work/vmlinux"
fi

# --- 7. The initramfs: static busybox, the modules in load order, /init -----------------------
wanted=(configfs irq_sim gpio-sim hid uhid hid-generic evdev
        virtio virtio_ring virtio_pci 9pnet 9pnet_virtio 9p)
order=()
declare -A seen=()
add_module() { # NAME: append NAME's dependencies, then NAME, to order (modules.dep is transitive)
  local name=$1 line path deps i
  line=$(grep -E "(^|/)${name}\.ko(\.[a-z]+)?:" "$moddir/modules.dep" | head -1) || true
  if [ -z "$line" ]; then
    grep -Eq "/${name}\.ko" "$moddir/modules.builtin" && return 0 # built in: nothing to load
    die "module $name is neither in $moddir/modules.dep nor built in"
  fi
  path=${line%%:*}
  read -r -a deps <<< "${line#*:}"
  for (( i = ${#deps[@]} - 1; i >= 0; i-- )); do # modprobe loads the list back to front
    [ -n "${seen[${deps[$i]}]:-}" ] || { seen[${deps[$i]}]=1; order+=("${deps[$i]}"); }
  done
  [ -n "${seen[$path]:-}" ] || { seen[$path]=1; order+=("$path"); }
}
for m in "${wanted[@]}"; do add_module "$m"; done

stage="$work/initramfs"
rm -rf "$stage"
mkdir -p "$stage"/{bin,dev,proc,sys,host,tmp,etc,"lib/modules/$kver"}
cp "$busybox_bin" "$stage/bin/busybox"
cp "$here/guest-init.sh" "$stage/init"
chmod 755 "$stage/init"
: > "$stage/etc/hwsim-modules"
for p in "${order[@]}"; do
  mkdir -p "$stage/lib/modules/$kver/$(dirname "$p")"
  cp "$moddir/$p" "$stage/lib/modules/$kver/$p"
  echo "$kver/$p" >> "$stage/etc/hwsim-modules"
done
echo "$kver" > "$stage/etc/hwsim-kernel"
(cd "$stage" && find . -print0 | LC_ALL=C sort -z | cpio --null -o -H newc --quiet) \
  > "$work/initramfs.cpio" || die "cpio failed"
echo "$recipe_hash" > "$work/ready"
ln -sfn "$(basename "$work")" "$cache_root/current"
say "guest image ready: $work (kernel $kver, ${#order[@]} modules, $(elapsed) s)"
