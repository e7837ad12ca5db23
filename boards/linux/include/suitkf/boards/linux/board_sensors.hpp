// The Linux board's sensor side, as the options pick it: the suit's CAN nodes on a SocketCAN
// interface (CanSyncSource over SocketCanPort), or a simulator's Xbus stream over TCP
// (firmware's XbusBusSource over a TcpStream, the bytes an MCU board reads on its UART).
#pragma once

#include <memory>
#include <string>

#include "suitkf/boards/linux/board_options.hpp"
#include "suitkf/boards/linux/can_sync_source.hpp"
#include "suitkf/firmware/xbus_bus_source.hpp"
#include "suitkf/linux/can/socket_can_port.hpp"
#include "suitkf/linux/tcp/tcp_stream.hpp"

namespace suitkf::linux_board {

class BoardSensors {
 public:
  // false with *error when the sensors cannot be reached.
  bool open(const BoardOptions& options, const firmware::SuitConfig& suit, const hal::Clock* clock,
            std::string* error);
  hal::SensorSource* source();
  const firmware::SampleLossCounter* losses() const;
  // Once per frame: reconnects a sensor link that went away (the CAN interface went down, the
  // simulator closed its socket), at most once a second.
  void maintain(hal::TimeUs now_us);
  std::string summary() const;

 private:
  linux_can::KernelCanSocketFactory can_factory_;
  std::unique_ptr<linux_can::SocketCanPort> can_port_;
  std::unique_ptr<CanSyncSource> can_source_;
  linux_tcp::TcpStream xbus_stream_;
  std::unique_ptr<firmware::XbusBusSource> xbus_source_;
  hal::TimeUs next_retry_us_ = 0;
};

}  // namespace suitkf::linux_board
