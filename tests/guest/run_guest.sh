#!/bin/bash
# run_guest.sh --kernel-dir GUEST_KERNELS --work DIR --peers PEERS [--timeout S] [--file F]...
#              [--extra PROGRAM2]... [--no-gadget] -- PROGRAM [ARGS...]
#
# Builds an initramfs for PROGRAM (build_initramfs.sh), boots Debian's kernel with it in
# qemu-system-x86_64, copies the guest console to stdout and exits with PROGRAM's exit status,
# or with 1 and a line "run_guest: FAILED: <why>" when the guest could not give one.
set -uo pipefail

die() {
  echo "run_guest: FAILED: $*" >&2
  exit 1
}

here=$(cd "$(dirname "$0")" && pwd)
kernels='' work='' peers='' timeout_s=60
files=()
while [ $# -gt 0 ]; do
  case $1 in
    --kernel-dir) kernels=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --peers) peers=$2; shift 2 ;;
    --timeout) timeout_s=$2; shift 2 ;;
    --file) files+=(--file "$2"); shift 2 ;;
    --extra) files+=(--extra "$2"); shift 2 ;;
    --no-gadget) files+=(--no-gadget); shift ;;
    --) shift; break ;;
    *) die "unknown option $1" ;;
  esac
done
if [ -z "$kernels" ] || [ -z "$work" ] || [ -z "$peers" ] || [ $# -lt 1 ]; then
  die "usage: $0 --kernel-dir DIR --work DIR --peers PEERS [--timeout S] -- PROGRAM [ARGS...]"
fi

qemu=$(command -v qemu-system-x86_64) || die "qemu-system-x86_64 is missing (package qemu-system-x86)"
kroot=$kernels/current
if [ ! -e "$kroot/vmlinuz" ] || [ ! -f "$kroot/modules.load" ]; then
  die "no guest kernel in $kroot: the guest_kernel_fetch test did not run or failed"
fi

rm -rf "$work"
mkdir -p "$work"
# A marker no program prints by chance: the runner trusts only this line.
marker="SUITKF-GUEST-$(od -An -N8 -tx1 /dev/urandom | tr -d ' \n')"
"$here/build_initramfs.sh" --kernel "$kroot" --out "$work/initrd.cpio" --marker "$marker" \
  --peers "$peers" ${files[@]+"${files[@]}"} -- "$@" || die "could not build the initramfs"

# /dev/ttyS1's far end: one FIFO that QEMU's pipe chardev opens read-write (no .in/.out
# files exist), so every byte the guest sends comes back to it. Local, nothing to serve, no
# port to collide with the tests running in parallel.
mkfifo "$work/uart1" || die "mkfifo"

console=$work/console.log
start=$(date +%s.%N)
timeout --kill-after=5 "$timeout_s" "$qemu" -m 512 -nographic -no-reboot -no-user-config \
  -nic none -serial mon:stdio -serial "pipe:$work/uart1" \
  -kernel "$kroot/vmlinuz" -initrd "$work/initrd.cpio" \
  -append "console=ttyS0 quiet panic=-1" </dev/null 2>&1 | tee "$console"
qemu_status=${PIPESTATUS[0]}
elapsed=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
echo "run_guest: guest ran ${elapsed}s (qemu status $qemu_status)"

# The marker may follow other output on its line (the firmware's escape codes, a program's
# unfinished line): take the text from the marker on.
results=$(tr -d '\r' <"$console" | grep -ao "$marker .*")
line=$(grep -a " status=" <<<"$results" | tail -n 1)
setup=$(grep -a " setup-failed: " <<<"$results" | tail -n 1)
if [ -z "$line" ]; then
  case $qemu_status in
    124 | 137) die "timed out after ${timeout_s}s: the guest printed no result" ;;
  esac
  die "the guest stopped (qemu status $qemu_status) without printing a result"
fi
[ -z "$setup" ] || echo "run_guest: FAILED: guest setup: ${setup#* setup-failed: }" >&2
status=${line##* status=}
case $status in
  '' | *[!0-9]*) die "unreadable result line: $line" ;;
esac
[ "$status" -eq 0 ] || echo "run_guest: the program under test exited with status $status" >&2
exit "$status"
