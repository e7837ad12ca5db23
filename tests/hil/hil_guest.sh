#!/bin/sh
# The end-to-end test in the kernel guest (NO_GADGET mode, tests/guest/README.md): the suit's CAN
# nodes play the real recording on vcan0, the Linux board reads them and makes its own USB gadget
# on dummy_udc.0, and on the host side of dummy_hcd the logger records it once per transport,
# through the real libusb (usb), hidapi (hid) and libserialport (acm) paths. Each log must read
# back with zero missed frames, a known suit in the hello and frames that decode (hil_log_check).
# Usage: hil_guest.sh RECORDING.csv RATE_HZ SECONDS_PER_TRANSPORT MIN_FRAMES
csv=$1
rate=$2
seconds=$3
min_frames=$4
status=0
cd /tmp || exit 125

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
usb_device_present() {
  for d in /sys/bus/usb/devices/*; do
    [ "$(cat "$d/idVendor" 2>/dev/null)" = 1209 ] && [ "$(cat "$d/idProduct" 2>/dev/null)" = 0001 ] &&
      [ -e "/dev/bus/usb/$(printf %03d "$(cat "$d/busnum")")/$(printf %03d "$(cat "$d/devnum")")" ] &&
      return 0
  done
  return 1
}
hidraw_present() { ls /dev/hidraw* >/dev/null 2>&1; }
show() {
  echo "---- $1"
  cat "$1"
}

/test/suitkf-can-nodes --can vcan0 --recording "$csv" --loop 2>nodes.err &
nodes=$!
/test/suitkf-linux-board --can vcan0 --gadget --rate "$rate" 2>board.err &
board=$!
if ! wait_for 15 usb_device_present || ! wait_for 10 test -e /dev/ttyACM0 || ! wait_for 10 hidraw_present; then
  echo "hil: the board's gadget was not enumerated"
  show board.err
  kill -TERM $board $nodes
  exit 1
fi
echo "hil: gadget enumerated after $(cut -d' ' -f1 /proc/uptime) s of guest uptime"

for t in usb hid acm; do
  /test/suitkf log -o "$t.slog" --device "$t" --duration "$seconds" --quiet >"$t.out" 2>&1 || status=1
  show "$t.out"
  /test/suitkf inspect "$t.slog" || status=1
  /test/hil_log_check "$t.slog" "$min_frames" || { status=1; dmesg | tail -n 8; }
done

kill -TERM $board
wait $board || { echo "hil: the board exited with $?"; status=1; }
kill -TERM $nodes
wait $nodes
show board.err
show nodes.err
echo "hil: status $status"
exit $status
