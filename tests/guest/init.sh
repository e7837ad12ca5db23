#!/bin/busybox sh
# /init of the kernel guest (tests/guest/README.md). Sets up what tests/guest/gadget_env.hpp
# promises, runs the program under test and prints "<marker> status=<N>" on the console, where
# the runner reads it. A setup failure prints "<marker> setup-failed: <why>" and status=125.
/bin/busybox --install -s /bin
export PATH=/bin HOME=/tmp TMPDIR=/tmp
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev
mount -t tmpfs tmpfs /tmp
mount -t tmpfs tmpfs /run
mkdir -p /dev/pts && mount -t devpts devpts /dev/pts

MARK=$(cat /test/marker)
finish() {
  echo
  echo "$MARK status=$1"
  sync
  poweroff -f
}
fail() {
  echo
  echo "$MARK setup-failed: $*"
  dmesg | tail -n 30
  finish 125
}
# wait_for SECONDS CONDITION...: polls every 50 ms.
wait_for() {
  n=$(($1 * 20))
  shift
  while ! "$@"; do
    n=$((n - 1))
    [ $n -gt 0 ] || return 1
    usleep 50000
  done
}

while read -r m; do
  insmod "/lib/modules/$m" || fail "insmod $m"
done </etc/modules.load

# SocketCAN: vcan0, up, nobody else on it.
ip link add dev vcan0 type vcan || fail "ip link add vcan0"
ip link set vcan0 up || fail "ip link set vcan0 up"

mount -t configfs configfs /sys/kernel/config || fail "mount configfs"
# NO_GADGET (cmake/guest_test.cmake): the program under test makes its own gadget on dummy_udc.0.
if [ ! -e /test/no_gadget ]; then
# The gadget: VID/PID and strings of gadget_env.hpp, functions acm, hid and FunctionFS.
G=/sys/kernel/config/usb_gadget/suitkf
mkdir "$G" || fail "mkdir $G"
echo 0x1209 >"$G/idVendor"
echo 0x0001 >"$G/idProduct"
echo 0x0100 >"$G/bcdDevice"
echo 0x0200 >"$G/bcdUSB"
# Miscellaneous / common class / interface association: a composite device with CDC-ACM.
echo 0xEF >"$G/bDeviceClass"
echo 0x02 >"$G/bDeviceSubClass"
echo 0x01 >"$G/bDeviceProtocol"
mkdir -p "$G/strings/0x409"
echo suitkf >"$G/strings/0x409/manufacturer"
echo "suitkf guest gadget" >"$G/strings/0x409/product"
echo guest-0001 >"$G/strings/0x409/serialnumber"
mkdir -p "$G/configs/c.1/strings/0x409"
echo "suitkf" >"$G/configs/c.1/strings/0x409/configuration"
echo 100 >"$G/configs/c.1/MaxPower"

mkdir "$G/functions/acm.usb0" || fail "acm function"
mkdir "$G/functions/hid.usb0" || fail "hid function"
echo 0 >"$G/functions/hid.usb0/protocol"
echo 0 >"$G/functions/hid.usb0/subclass"
echo 64 >"$G/functions/hid.usb0/report_length"
# Usage page 0xFF00, usage 1; 64 input bytes and 64 output bytes (0..255); no report ids.
printf '\x06\x00\xff\x09\x01\xa1\x01\x15\x00\x26\xff\x00\x75\x08\x95\x40\x09\x01\x81\x02\x95\x40\x09\x01\x91\x02\xc0' \
  >"$G/functions/hid.usb0/report_desc"
mkdir "$G/functions/ffs.vendor" || fail "ffs function"
# ffs.vendor first: it binds first and so gets bulk IN 0x81 (peers/ffs_descriptors.hpp).
for f in ffs.vendor acm.usb0 hid.usb0; do
  ln -s "$G/functions/$f" "$G/configs/c.1/" || fail "link $f"
done

# FunctionFS binds only once its peer has written the descriptors: ep1 and ep2 appear then.
mkdir -p /dev/ffs-vendor
mount -t functionfs vendor /dev/ffs-vendor || fail "mount functionfs"
/test/guest_peers ffs /dev/ffs-vendor &
wait_for 5 test -e /dev/ffs-vendor/ep2 ||
  fail "the FunctionFS peer wrote no descriptors (/dev/ffs-vendor has: $(ls /dev/ffs-vendor))"

echo dummy_udc.0 >"$G/UDC" || fail "bind dummy_udc.0"
/test/guest_peers acm /dev/ttyGS0 &
wait_for 5 test -e /dev/hidg0 || fail "no /dev/hidg0"
/test/guest_peers hid /dev/hidg0 &

# The host side has enumerated when cdc-acm, hidraw and usbfs all show the device.
usb_device_present() {
  for d in /sys/bus/usb/devices/*; do
    [ "$(cat "$d/idVendor" 2>/dev/null)" = 1209 ] && [ "$(cat "$d/idProduct" 2>/dev/null)" = 0001 ] &&
      [ -e "/dev/bus/usb/$(printf %03d "$(cat "$d/busnum")")/$(printf %03d "$(cat "$d/devnum")")" ] &&
      return 0
  done
  return 1
}
hidraw_present() { ls /dev/hidraw* >/dev/null 2>&1; }
wait_for 10 test -e /dev/ttyACM0 || fail "no /dev/ttyACM0"
wait_for 10 hidraw_present || fail "no /dev/hidraw*"
wait_for 10 usb_device_present || fail "no 1209:0001 in /dev/bus/usb"
fi

set --
while IFS= read -r a; do set -- "$@" "$a"; done </test/args
cd /tmp || fail "cd /tmp"
echo "guest: ready after $(cut -d' ' -f1 /proc/uptime) s of guest uptime; running $(cat /test/program)"
"$(cat /test/program)" "$@"
finish $?
