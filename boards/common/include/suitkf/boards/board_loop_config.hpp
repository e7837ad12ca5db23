// The loop settings every board of this repository runs with (and the host runs of the same
// loop that the QEMU tests compare against): the suit's rate, waiting for the host's Start so
// that frame 0 is the first instant after it, diagnostics once a second.
#pragma once

#include "suitkf/boards/suit_definition.hpp"
#include "suitkf/estimator/device_defaults.hpp"
#include "suitkf/firmware/loop_config.hpp"

namespace suitkf::boards {

inline firmware::LoopConfig board_loop_config(const char* board_name, uint16_t board_id = 0) {
  firmware::LoopConfig c;
  c.rate_hz = kSuitRateHz;
  c.collect_fraction = 0.7f;
  c.diagnostics_every_frames = 100;
  c.run_without_host = false;
  c.use_constraints = true;
  // Each sensor's heading error through the hinges (heading_alignment.hpp): off. On an
  // uncalibrated suit it takes mounting errors for heading (17-28 deg on the real recording),
  // and where a start's samples come late (sensor_faults_qemu_test) it takes them frames later
  // than the clean run: the boards run it once it acts on calibrated mountings only.
  c.heading_alignment = false;
  c.filter = worn_suit_filter_settings(kSuitSensorNoiseDeg, kSuitRateHz);
  c.constraints = worn_suit_constraint_settings();
  c.board.name = board_name;
  c.board.board_id = board_id;
  return c;
}

}  // namespace suitkf::boards
