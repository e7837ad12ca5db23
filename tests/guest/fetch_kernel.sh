#!/bin/bash
# fetch_kernel.sh GUEST_DIR
#
# Puts Debian's current amd64 kernel into GUEST_DIR (a folder of the build tree), once:
#   GUEST_DIR/cache/linux-image-*.deb      the package, kept and reused
#   GUEST_DIR/kernel/<version>/            dpkg -x of it, with a depmod-generated modules.dep
#   GUEST_DIR/kernel/current               -> <version>
#   GUEST_DIR/kernel/<version>/modules.load  the guest's modules in insmod order
# Nothing is installed on the machine. Exits non-zero, with the reason on stderr, when the
# kernel cannot be had: the guest tests require this step (a ctest fixture), so they fail too.
set -euo pipefail

die() {
  echo "guest_kernel_fetch: FAILED: $*" >&2
  exit 1
}

# The first existing path of a glob's expansion, or nothing.
first_match() {
  for f in "$@"; do
    if [ -e "$f" ]; then
      echo "$f"
      return 0
    fi
  done
  return 0
}

[ $# -eq 1 ] || die "usage: $0 GUEST_DIR"
guest_dir=$1
cache=$guest_dir/cache
kernels=$guest_dir/kernel
mkdir -p "$cache" "$kernels"

for tool in apt-cache apt-get dpkg depmod modprobe; do
  command -v "$tool" >/dev/null || die "'$tool' is missing (packages apt, dpkg, kmod)"
done

# The modules /init loads (tests/guest/README.md); their dependencies come from modules.dep.
wanted=(can can-raw can-dev vcan
  usb-common usbcore udc-core configfs libcomposite dummy_hcd
  u_serial usb_f_acm usb_f_hid usb_f_fs cdc-acm hid usbhid hid-generic)

# Several ctest runs of one build tree may start at once: one fetches, the others wait.
exec 9>"$guest_dir/.fetch.lock"
flock 9

# The version is resolved now, not hard-coded: linux-image-amd64 depends on the current one.
package=$(apt-cache depends linux-image-amd64 2>/dev/null |
  sed -n 's/^ *Depends: \(linux-image-[0-9].*-amd64\)$/\1/p' | head -n 1 || true)
if [ -z "$package" ]; then
  die "apt-cache cannot resolve linux-image-amd64 (run 'apt-get update' first)"
fi
version=${package#linux-image-}
root=$kernels/$version

if [ ! -f "$root/modules.load" ]; then
  deb=$(first_match "$cache/${package}"_*.deb)
  if [ -z "$deb" ]; then
    echo "guest_kernel_fetch: downloading $package"
    # apt-get download writes into the current folder; _apt cannot write to the build tree,
    # so apt falls back to downloading as root and says so: that warning is expected.
    (cd "$cache" && apt-get download -q "$package" 2>&1 | grep -v '^W: Download is performed unsandboxed') ||
      true
    deb=$(first_match "$cache/${package}"_*.deb)
    [ -n "$deb" ] || die "apt-get download $package failed (no network or no apt source?)"
  fi
  rm -rf "$root.tmp"
  mkdir -p "$root.tmp"
  dpkg -x "$deb" "$root.tmp/x" || die "dpkg -x $deb failed"
  vmlinuz=$(first_match "$root.tmp"/x/boot/vmlinuz-*)
  [ -n "$vmlinuz" ] || die "$deb has no boot/vmlinuz-*"
  modules=$root.tmp/x/lib/modules/$version
  [ -d "$modules" ] || die "$deb has no lib/modules/$version"
  # The package ships no modules.dep (the machine's depmod makes it at install): make it here.
  depmod -b "$root.tmp/x" "$version" || die "depmod failed"
  load=()
  for m in "${wanted[@]}"; do
    deps=$(modprobe -d "$root.tmp/x" -S "$version" --show-depends "$m" 2>&1) ||
      die "module $m: $deps"
    while read -r verb path _; do
      [ "$verb" = insmod ] || continue
      rel=${path#"$modules"/}
      case " ${load[*]-} " in *" $rel "*) ;; *) load+=("$rel") ;; esac
    done <<<"$deps"
  done
  printf '%s\n' "${load[@]}" >"$root.tmp/modules.load.tmp"
  ln -s "x/boot/$(basename "$vmlinuz")" "$root.tmp/vmlinuz"
  ln -s "x/lib/modules/$version" "$root.tmp/modules"
  mv "$root.tmp/modules.load.tmp" "$root.tmp/modules.load"
  rm -rf "$root"
  mv "$root.tmp" "$root"
fi
ln -sfn "$version" "$kernels/current"
echo "guest_kernel_fetch: kernel $version ready in $root ($(wc -l <"$root/modules.load") modules)"
