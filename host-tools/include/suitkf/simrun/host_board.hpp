// The boards' device loop built for the host (board "host"): the same XbusBusSource, DeviceLoop,
// suit and loop settings as boards/common/board_main.hpp, over a virtual clock, a sensor port
// that serves the prepared byte stream (at most 32 bytes per read, as a flooded UART would; once
// it is exhausted a read waits out its timeout on the virtual clock) and a host link that takes
// the host's bytes once and keeps every byte the device sends, as a UART to the host would carry
// them. It ends as the QEMU images do: when no sensor byte has arrived for
// boards::kIdleFramesToEnd frames after the first one. Deterministic and fast (for tests).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace suitkf::simrun {

enum class HostScalar { kFloat, kFixed32 };

struct HostBoardRun {
  std::vector<uint8_t> device_bytes;  // the host-link UART's output, COBS frames as sent
  uint32_t frames_run = 0;
  uint32_t overruns = 0;
  std::string error;  // the loop could not be configured
};

// max_frames bounds the run (a stream that never ends).
HostBoardRun run_host_board(HostScalar scalar, const std::vector<uint8_t>& sensor_bytes,
                            const std::vector<uint8_t>& host_bytes, uint32_t max_frames,
                            bool heading_alignment = false);

}  // namespace suitkf::simrun
