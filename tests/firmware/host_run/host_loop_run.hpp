// The device loop of the boards, run on the host over fakes: the same XbusBusSource over a byte
// port that serves the prepared sensor stream, a fake clock, and a fake host link that sends
// `before_start` and then Start (as the QEMU runner does, so that the settings apply from frame
// 0 on whenever the image reads them) and keeps every pose frame. The QEMU images run the same
// code on the same bytes, so their pose frames can be compared frame by frame.
#pragma once

#include <cstdint>
#include <vector>

#include "fakes/fake_byte_port.hpp"
#include "fakes/fake_clock.hpp"
#include "fakes/fake_host_link.hpp"
#include "suitkf/boards/board_loop_config.hpp"
#include "suitkf/boards/suit_definition.hpp"
#include "suitkf/firmware/device_loop.hpp"
#include "suitkf/firmware/xbus_bus_source.hpp"

namespace suitkf::firmware_test {

template <class S>
std::vector<protocol::PoseFrame> run_host_loop(
    const std::vector<uint8_t>& sensor_bytes, int frames,
    const std::vector<protocol::Command>& before_start = {}, size_t chunk = 32,
    bool heading_alignment = true) {
  using namespace suitkf;
  fakes::FakeClock clock;
  fakes::FakeBytePort port(&clock, sensor_bytes, chunk);
  fakes::FakeHostLink link;
  firmware::XbusBusSource source(&port, &clock, boards::kSuit, boards::kSuitRateHz);
  static firmware::DeviceLoop<S, boards::kSuitSegments> loop;  // large: not on the stack
  firmware::LoopPorts ports;
  ports.clock = &clock;
  ports.sensors = &source;
  ports.link = &link;
  ports.losses = &source;
  std::vector<protocol::PoseFrame> out;
  firmware::LoopConfig config = boards::board_loop_config("host");
  config.heading_alignment = config.heading_alignment && heading_alignment;
  if (loop.configure(boards::kSuit, config, ports) != Status::kOk) {
    return out;
  }
  for (const protocol::Command& c : before_start) link.inject_command(c);
  protocol::Command start;
  start.code = protocol::CommandCode::kStart;
  start.token = 1;
  link.inject_command(start);
  // One frame to read the Start, then one per row of input.
  for (int i = 0; i <= frames; ++i) loop.run_frame();
  for (const auto& m : link.received()) {
    if (m.type == protocol::MessageType::kPoseFrame) out.push_back(m.pose);
  }
  return out;
}

}  // namespace suitkf::firmware_test
