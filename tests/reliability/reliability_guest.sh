#!/bin/sh
# Faults into the Linux board in the kernel guest (NO_GADGET mode, tests/guest/README.md): the
# suit's CAN nodes play the real recording on vcan0, the board reads them and is its own USB
# gadget, and `suitkf log` records it over libusb the whole time, through, one after the other:
# a babbling node (orientation frames of node 5 as fast as the kernel takes them), CAN error
# frames (controller, protocol, no-ack, bus-off, restarted), vcan0 down for half a second and up
# again, and the gadget unplugged (UDC unbound) for half a second and replugged. The board must
# keep its rate (its diagnostics), count the faults, and resume when the bus is back; the logger
# must reconnect by itself, and the log must account for every frame (fault_log_check).
# Usage: reliability_guest.sh RECORDING.csv RATE_HZ
csv=$1
rate=$2
status=0
cd /tmp || exit 125

wait_for() {  # wait_for SECONDS CONDITION...: polls every 50 ms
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
      return 0
  done
  return 1
}
log_bigger_than() { [ -f faults.slog ] && [ "$(wc -c <faults.slog)" -gt "$1" ]; }
log_grows() {  # the logger is writing frames again: the log grew by 4 kB since $1
  [ "$(wc -c <faults.slog)" -gt $(($1 + 4096)) ]
}
show() {
  echo "---- $1"
  cat "$1"
}
step() { echo "reliability: $(cut -d' ' -f1 /proc/uptime) s: $*"; }

/test/suitkf-can-nodes --can vcan0 --recording "$csv" --loop 2>nodes.err &
nodes=$!
/test/suitkf-linux-board --can vcan0 --gadget --rate "$rate" 2>board.err &
board=$!
if ! wait_for 15 usb_device_present; then
  echo "reliability: the board's gadget was not enumerated"
  show board.err
  exit 1
fi
/test/suitkf log -o faults.slog --device usb --duration 16 --quiet >logger.out 2>&1 &
logger=$!
wait_for 10 log_bigger_than 20000 || { echo "reliability: nothing logged"; status=1; }

step "a babbling node"
/test/can_fault_tool babble vcan0 5 20000 || status=1
size=$(wc -c <faults.slog)
wait_for 5 log_grows "$size" || { echo "reliability: no frames after the babbling"; status=1; }

step "error frames"
/test/can_fault_tool errors vcan0 || status=1
size=$(wc -c <faults.slog)
wait_for 5 log_grows "$size" || { echo "reliability: no frames after the error frames"; status=1; }

step "vcan0 down for 0.5 s"
ip link set vcan0 down
usleep 500000
ip link set vcan0 up
step "vcan0 up"
size=$(wc -c <faults.slog)
wait_for 5 log_grows "$size" || { echo "reliability: no frames after the bus came back"; status=1; }
usleep 1500000  # the board retries its socket once a second: fresh samples again after that

step "the gadget unplugged for 0.5 s"
udc=/sys/kernel/config/usb_gadget/suitkf-board/UDC
echo "" >"$udc"
usleep 500000
echo dummy_udc.0 >"$udc"
step "replugged"
wait_for 10 usb_device_present || { echo "reliability: the gadget did not come back"; status=1; }
size=$(wc -c <faults.slog)
wait_for 10 log_grows "$size" || { echo "reliability: the logger did not reconnect"; status=1; }

wait $logger || { echo "reliability: the logger exited with $?"; status=1; }
show logger.out
kill -TERM $board
wait $board || { echo "reliability: the board exited with $?"; status=1; }
kill -TERM $nodes
wait $nodes
show board.err
show nodes.err
/test/suitkf inspect faults.slog || status=1
/test/fault_log_check faults.slog "$rate" || status=1
# The board counted what it saw: the babble (duplicates or overflows), the error frames, the
# interface going down.
summary=$(grep 'stopped after' board.err)
for what in "bus errors" "disconnects"; do
  n=$(echo "$summary" | sed -n "s/.* \([0-9]*\) $what.*/\1/p")
  echo "reliability: the board counted $n $what"
  [ "${n:-0}" -gt 0 ] || { echo "reliability: FAIL: no $what counted"; status=1; }
done
dup=$(echo "$summary" | sed -n 's/.* \([0-9]*\) duplicate.*/\1/p')
ovf=$(echo "$summary" | sed -n 's/.* \([0-9]*\) overflows.*/\1/p')
echo "reliability: the babble: $dup duplicates, $ovf overflows"
[ $((${dup:-0} + ${ovf:-0})) -gt 0 ] || { echo "reliability: FAIL: the babble went unseen"; status=1; }
echo "reliability: status $status"
exit $status
