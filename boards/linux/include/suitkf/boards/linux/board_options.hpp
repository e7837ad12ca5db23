// The command line of suitkf-linux-board: where the sensors are, where the host is, the rate and
// how many frames to run.
#pragma once

#include <cstdint>
#include <string>

namespace suitkf::linux_board {

inline constexpr const char* kBoardUsage =
    "usage: suitkf-linux-board SENSORS HOST [--rate HZ] [--frames N]\n"
    "  SENSORS: --can IFACE             the suit's CAN nodes on a SocketCAN interface (SYNC each\n"
    "                                   instant, one orientation frame per node)\n"
    "           --sensors-tcp HOST:PORT the Xbus multi-sensor byte stream from a simulator\n"
    "  HOST:    --gadget [--udc NAME]   a USB gadget (configfs, suitkf VID/PID): vendor bulk,\n"
    "                                   CDC-ACM and HID; the host may use any of them\n"
    "           --host-tcp PORT [--host-address ADDR]  one TCP client at a time (default\n"
    "                                   address 127.0.0.1)\n"
    "           --host-serial PATH[@BAUD]  a UART (default 1000000 baud)\n"
    "  --rate HZ    frames per second, 60..1000 (default 100, the suit's sensor rate)\n"
    "  --frames N   stop after N pose frames since the host's Start (default: until SIGTERM)\n"
    "  --priority P run the loop thread SCHED_FIFO at priority P (1..99; needs CAP_SYS_NICE)\n"
    "  --calibration FILE  keep the wearer's calibration in FILE across restarts (read at start,\n"
    "               written when a calibration ends; a corrupt file is reported and ignored)\n";

enum class SensorKind : uint8_t { kNone, kCan, kXbusTcp };
enum class HostKind : uint8_t { kNone, kGadget, kTcp, kSerial };

struct BoardOptions {
  SensorKind sensors = SensorKind::kNone;
  std::string can_interface;
  std::string sensors_host;
  uint16_t sensors_port = 0;
  HostKind host = HostKind::kNone;
  std::string udc;
  std::string host_address = "127.0.0.1";
  uint16_t host_port = 0;
  std::string serial_path;
  uint32_t serial_baud = 1000000;
  float rate_hz = 100.0f;
  uint32_t frames = 0;           // 0: until SIGTERM
  int priority = 0;              // SCHED_FIFO priority of the loop thread; 0: normal scheduling
  std::string calibration_file;  // empty: the calibration is not kept
  bool help = false;
};

// false with *error (one line) on bad usage.
bool parse_board_options(int argc, const char* const* argv, BoardOptions* out, std::string* error);

}  // namespace suitkf::linux_board
