#!/usr/bin/env bash
# setup-gpiod2.sh: builds libgpiod 2.x (the C library and its header only) from Debian 13
# (trixie)'s own source package into the hwsim cache, so that a second panolight build can be
# configured, linked and run against the real v2 API (docs/hwsim.md, "libgpiod v2"). Debian 12
# ships only libgpiod 1.6, and trixie's binary .debs need a newer glibc than bookworm's.
#
# The source comes through apt with a private source list (deb-src trixie main) and private
# list folders: the host's apt configuration is not touched. apt checks the Sources index
# against the Debian archive keyring (InRelease); the tarballs are then checked here against
# the SHA256 sums of that index. Debian's patches (debian/patches/series) are applied.
# Cached in <cache>/libgpiod-<version>/ (prefix/ holds include/, lib/ and lib/pkgconfig);
# `gpiod2-current` links the newest; a second run only checks and prints the prefix.
#
# Usage: scripts/hwsim/setup-gpiod2.sh [--force] [--print-prefix]
#   --force         fetch and build again even if the cache looks complete
#   --print-prefix  print only the prefix (for PKG_CONFIG_PATH=<prefix>/lib/pkgconfig)
set -euo pipefail

cache_root=${PANOLIGHT_HWSIM_CACHE:-${XDG_CACHE_HOME:-/var/cache}/panolight-hwsim}
suite=${PANOLIGHT_GPIOD2_SUITE:-trixie}
mirror=${PANOLIGHT_GPIOD2_MIRROR:-http://deb.debian.org/debian}
force=0
print_prefix=0
while [ $# -gt 0 ]; do
  case "$1" in
    --force) force=1 ;;
    --print-prefix) print_prefix=1 ;;
    -h|--help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "gpiod2 setup: unknown option '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done

die() { echo "gpiod2 setup: error: $*" >&2; exit 1; }
say() { [ "$print_prefix" = 1 ] || echo "gpiod2 setup: $*"; }
t_start=$(date +%s.%N)
elapsed() { awk -v a="$t_start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }'; }

# The recipe: a change to this file invalidates the cached build.
recipe_hash=$(sha256sum "$0" | cut -c1-16)
ready() { # DIR -> 0 if DIR holds a complete build made by this recipe
  [ -f "$1/ready" ] && [ "$(cat "$1/ready")" = "$recipe_hash" ] &&
    [ -s "$1/prefix/include/gpiod.h" ] && [ -s "$1/prefix/lib/pkgconfig/libgpiod.pc" ]
}
current="$cache_root/gpiod2-current"
if [ "$force" = 0 ] && [ -L "$current" ] && ready "$current"; then
  prefix=$(readlink -f "$current")/prefix
  [ "$print_prefix" = 1 ] && echo "$prefix" || say "ready: $prefix ($(elapsed) s)"
  exit 0
fi

for tool in apt-get apt-cache sha256sum tar xz patch make cc; do
  command -v "$tool" >/dev/null || die "'$tool' not found (Debian: apt-get install build-essential xz-utils patch)"
done

# --- 1. The trixie Sources index, privately -----------------------------------------------
apt_dir="$cache_root/apt-$suite"
mkdir -p "$apt_dir/lists/partial" "$apt_dir/archives/partial"
echo "deb-src $mirror $suite main" > "$apt_dir/sources.list"
apt_opts=(-o "Dir::Etc::SourceList=$apt_dir/sources.list" -o "Dir::Etc::SourceParts=/dev/null"
          -o "Dir::State::Lists=$apt_dir/lists" -o "Dir::Cache::Archives=$apt_dir/archives"
          -o "APT::Get::List-Cleanup=0" -o "APT::Sandbox::User=root")
say "fetching the $suite Sources index ($mirror)"
apt-get "${apt_opts[@]}" -qq update >/dev/null 2>"$apt_dir/update.log" ||
  die "apt-get update for deb-src $suite failed (no mirror or bad signature?): $(tail -n 3 "$apt_dir/update.log" | tr '\n' ' ')"
record=$(apt-cache "${apt_opts[@]}" showsrc libgpiod 2>/dev/null | awk 'BEGIN{RS=""} NR==1')
[ -n "$record" ] || die "no libgpiod source package in $suite"
version=$(awk '/^Version:/ {print $2; exit}' <<< "$record")
case "$version" in 2.*) ;; *) die "$suite's libgpiod is $version, not 2.x" ;; esac
upstream=${version%-*}
upstream=${upstream#*:}
build_dir="$cache_root/libgpiod-$version"
# "sha256 size name" lines of the tarballs, from the signed index
sums=$(awk '/^Checksums-Sha256:/ {on=1; next} on && /^ / {print $1, $2, $3; next} on {exit}' <<< "$record" |
       grep -E '\.tar\.(xz|gz|bz2)$' || true)
[ -n "$sums" ] || die "no tarball checksums in the $suite Sources record of libgpiod $version"

# --- 2. The source tarballs, checked ---------------------------------------------------------
src_dir="$build_dir/download"
mkdir -p "$src_dir"
say "libgpiod $version: downloading the source"
# The .dsc is not needed (nothing is unpacked with dpkg-source; the tarballs are checked against
# the signed index below), and some mirrors lack the .dsc of a point release: apt-get's status is
# not trusted either way, every tarball is checked.
(cd "$src_dir" && apt-get "${apt_opts[@]}" -qq source --download-only "libgpiod=$version") \
  >"$build_dir/download.log" 2>&1 || true
orig=""
debian_tar=""
while read -r sum size name; do
  [ -f "$src_dir/$name" ] ||
    die "$name was not downloaded: $(grep -E '^(E|W):' "$build_dir/download.log" | head -n 3 | tr '\n' ' ')"
  [ "$(stat -c %s "$src_dir/$name")" = "$size" ] || die "$name: size differs from the $suite index"
  echo "$sum  $src_dir/$name" | sha256sum -c --quiet - || die "$name: SHA256 differs from the $suite index"
  case "$name" in *.orig.tar.*) orig=$name ;; *.debian.tar.*) debian_tar=$name ;; esac
done <<< "$sums"
[ -n "$orig" ] || die "no .orig tarball for libgpiod $version"
say "checked $(wc -l <<< "$sums") tarballs against the $suite index (SHA256)"

# --- 3. Unpack, Debian's patches, build the C library ---------------------------------------
work="$build_dir/src"
rm -rf "$work" "$build_dir/prefix"
mkdir -p "$work"
tar -xf "$src_dir/$orig" -C "$work" --strip-components=1
if [ -n "$debian_tar" ]; then
  tar -xf "$src_dir/$debian_tar" -C "$work"
  if [ -f "$work/debian/patches/series" ]; then
    while read -r p _; do
      case "$p" in ''|'#'*) continue ;; esac
      patch -d "$work" -p1 -s < "$work/debian/patches/$p" || die "Debian patch $p does not apply"
    done < "$work/debian/patches/series"
  fi
fi
[ -x "$work/configure" ] || die "libgpiod $upstream's tarball has no configure script"
say "building libgpiod $upstream (C library and header only)"
jobs=$(nproc 2>/dev/null || echo 2)
(
  cd "$work"
  ./configure -q --prefix="$build_dir/prefix" --disable-static --enable-shared \
    --disable-tools --disable-tests --disable-examples --disable-bindings-cxx \
    --disable-bindings-python --disable-bindings-rust --disable-bindings-glib
  make -s -j"$jobs" -C lib
  make -s -C lib install
  make -s -C include install
) >"$build_dir/build.log" 2>&1 || die "building libgpiod $upstream failed (log: $build_dir/build.log)"
rm -f "$build_dir/prefix/lib/libgpiod.la"
grep -q "^Version: $upstream" "$build_dir/prefix/lib/pkgconfig/libgpiod.pc" ||
  die "the installed libgpiod.pc does not say version $upstream"
rm -rf "$work"
echo "$recipe_hash" > "$build_dir/ready"
ln -sfn "$(basename "$build_dir")" "$current"
if [ "$print_prefix" = 1 ]; then echo "$build_dir/prefix"; else say "ready: $build_dir/prefix ($(elapsed) s)"; fi
