// What every MCU board's main() does once its drivers are up: configure the device loop on the
// shared suit and run it forever. Images built for the QEMU tests (SUITKF_SEMIHOSTING) end the
// run through semihosting once the sensor stream has ended: no sensor byte for kIdleFramesToEnd
// frames after the first one. The exit status is 0, or 2 if the loop could not be configured.
#pragma once

#include <cstdint>

#include "suitkf/boards/board_loop_config.hpp"
#include "suitkf/boards/suit_definition.hpp"
#include "suitkf/firmware/device_loop.hpp"
#include "suitkf/firmware/xbus_bus_source.hpp"
#if defined(SUITKF_SEMIHOSTING)
#include "suitkf/boards/semihosting.hpp"
#endif

namespace suitkf::boards {

inline constexpr uint32_t kIdleFramesToEnd = 2;

struct BoardIo {
  hal::Clock* clock = nullptr;
  hal::BytePort* sensor_port = nullptr;
  hal::HostLink* link = nullptr;
  firmware::BoardControl* control = nullptr;
  firmware::ConfigStore* store = nullptr;  // where the calibration is kept, if the board has one
  const char* name = "";
  uint16_t board_id = 0;
};

template <class S>
[[noreturn]] void run_board(const BoardIo& io) {
  static firmware::XbusBusSource source(io.sensor_port, io.clock, kSuit, kSuitRateHz);
  static firmware::DeviceLoop<S, kSuitSegments> loop;
  firmware::LoopPorts ports;
  ports.clock = io.clock;
  ports.sensors = &source;
  ports.link = io.link;
  ports.board = io.control;
  ports.losses = &source;
  ports.store = io.store;
  const Status st = loop.configure(kSuit, board_loop_config(io.name, io.board_id), ports);
#if defined(SUITKF_SEMIHOSTING)
  if (st != Status::kOk) semihosting::exit(2);
  uint32_t last_bytes = 0, idle = 0;
  for (;;) {
    loop.run_frame();
    const uint32_t bytes = source.bytes_received();
    idle = (bytes == last_bytes && bytes > 0) ? idle + 1 : 0;
    last_bytes = bytes;
    if (idle >= kIdleFramesToEnd) {
      char n[11];
      semihosting::write(io.name);
      semihosting::write(": input ended after ");
      semihosting::write(semihosting::format_u32(loop.sequence(), n));
      semihosting::write(" frames, overruns ");
      semihosting::write(semihosting::format_u32(loop.overruns(), n));
      semihosting::write("\n");
      semihosting::exit(0);
    }
  }
#else
  (void)st;  // nothing to report to without a host: the hello says what the board is
  for (;;) loop.run_frame();
#endif
}

}  // namespace suitkf::boards
