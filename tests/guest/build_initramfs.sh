#!/bin/bash
# build_initramfs.sh --kernel KROOT --out INITRD --marker TOKEN --peers PEERS [--file F]...
#                    [--extra PROGRAM2]... [--no-gadget] -- PROGRAM [ARGS...]
#
# Makes the guest's initramfs (an uncompressed newc cpio: the kernel unpacks it faster under
# software emulation than a gzip one) holding busybox-static, /init, the kernel modules listed in
# KROOT/modules.load, the gadget-side peers, the program under test with its arguments, every
# shared library ldd lists for the binaries, and each extra file F at its own absolute path.
# Each PROGRAM2 goes to /test/<its file name> with its libraries; PROGRAM may be a shell script.
# --no-gadget: /init builds no gadget and starts no peers (the program makes its own gadget).
set -euo pipefail

die() {
  echo "build_initramfs: FAILED: $*" >&2
  exit 1
}

here=$(cd "$(dirname "$0")" && pwd)
kroot='' out='' marker='' peers=''
files=()
extras=()
no_gadget=0
while [ $# -gt 0 ]; do
  case $1 in
    --kernel) kroot=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --marker) marker=$2; shift 2 ;;
    --peers) peers=$2; shift 2 ;;
    --file) files+=("$2"); shift 2 ;;
    --extra) extras+=("$2"); shift 2 ;;
    --no-gadget) no_gadget=1; shift ;;
    --) shift; break ;;
    *) die "unknown option $1" ;;
  esac
done
if [ -z "$kroot" ] || [ -z "$out" ] || [ -z "$marker" ] || [ -z "$peers" ] || [ $# -lt 1 ]; then
  die "usage: $0 --kernel KROOT --out INITRD --marker TOKEN --peers PEERS -- PROGRAM [ARGS...]"
fi
program=$1
shift

busybox=/bin/busybox
[ -x "$busybox" ] || die "$busybox is missing (package busybox-static)"
case $(ldd "$busybox" 2>&1 || true) in *"not a dynamic executable"*) ;; *) false ;; esac ||
  die "$busybox is dynamically linked: install busybox-static"
command -v cpio >/dev/null || die "cpio is missing (package cpio)"
[ -f "$kroot/modules.load" ] || die "no kernel in $kroot (the guest_kernel_fetch test sets it up)"
[ -x "$program" ] || die "program under test $program is not built"
[ -x "$peers" ] || die "gadget peers $peers are not built"

root=$(mktemp -d "${out}.root.XXXXXX")
trap 'rm -rf "$root"' EXIT
mkdir -p "$root"/{bin,dev,proc,sys,tmp,run,etc,test,lib/modules}
cp "$busybox" "$root/bin/busybox"
cp "$here/init.sh" "$root/init"
chmod 755 "$root/init"

# Modules keep their relative paths; /init loads them in the order of modules.load.
while read -r rel; do
  mkdir -p "$root/lib/modules/$(dirname "$rel")"
  cp "$kroot/modules/$rel" "$root/lib/modules/$rel"
done <"$kroot/modules.load"
cp "$kroot/modules.load" "$root/etc/modules.load"

# A binary with the libraries ldd resolves for it (the loader too), each at its host path.
copy_with_libraries() {
  local bin=$1 dest=$2
  cp "$bin" "$root$dest"
  local libs
  libs=$( (ldd "$bin" 2>/dev/null || true) | sed -n 's/.*=> \(\/[^ ]*\) .*/\1/p; s/^[[:space:]]*\(\/[^ ]*\) (0x.*/\1/p')
  for lib in $libs; do
    mkdir -p "$root$(dirname "$lib")"
    cp -L "$lib" "$root$lib"
  done
}
copy_with_libraries "$peers" /test/guest_peers
copy_with_libraries "$program" "/test/$(basename "$program")"
for x in ${extras[@]+"${extras[@]}"}; do
  [ -x "$x" ] || die "program $x is not built"
  copy_with_libraries "$x" "/test/$(basename "$x")"
done
[ "$no_gadget" -eq 0 ] || : >"$root/test/no_gadget"
echo "/test/$(basename "$program")" >"$root/test/program"
# One argument a line, so that /init passes them on unchanged.
: >"$root/test/args"
for a in "$@"; do printf '%s\n' "$a" >>"$root/test/args"; done
printf '%s\n' "$marker" >"$root/test/marker"
for f in ${files[@]+"${files[@]}"}; do
  [ -e "$f" ] || die "extra file $f does not exist"
  mkdir -p "$root$(dirname "$f")"
  cp -rL "$f" "$root$f"
done
# x86_64 binaries look for the loader at /lib64; Debian keeps the real file in /lib/x86_64-linux-gnu.
[ -e "$root/lib64" ] || ln -s lib "$root/lib64"

(cd "$root" && find . -print0 | cpio --null -o -H newc --quiet --owner=0:0) >"$out.tmp"
mv "$out.tmp" "$out"
