// The device loop's settings: frame rate, how long a frame waits for its samples, how often it
// reports, and what it says about itself in the hello.
#pragma once

#include <cstdint>

#include "suitkf/estimator/heading_alignment.hpp"
#include "suitkf/estimator/joint_constraints.hpp"
#include "suitkf/estimator/skeleton_filter.hpp"
#include "suitkf/hal/clock.hpp"

namespace suitkf::firmware {

inline constexpr float kMinRateHz = 60.0f;
inline constexpr float kMaxRateHz = 1000.0f;

struct BoardIdentity {
  uint16_t board_id = 0;  // numbering: boards/README.md
  const char* name = "";  // up to 16 bytes go into the hello
  uint8_t firmware_major = 0;
  // 0.2: SetJointAxis, the averaged mounting calibration; 0.3: SetFacing; 0.4: the
  // calibration report (CalibrationChunk).
  uint8_t firmware_minor = 4;
  uint16_t firmware_patch = 0;
};

struct LoopConfig {
  float rate_hz = 100.0f;  // 60..1000: the pose-frame rate and the filter's step
  // Share of the frame period spent waiting for samples; the rest is for the filter and the link.
  // 0.7 leaves 3 ms at 100 Hz, ten times the float filter's time on a 168 MHz M4F.
  float collect_fraction = 0.7f;
  uint32_t diagnostics_every_frames = 100;  // about 1 s at 100 Hz
  // true: estimate from boot and drop the pose frames until a host sends Start (a suit that is
  // worn before the host connects). false: wait for Start before sampling, so that frame 0 is the
  // first instant after Start (the QEMU tests rely on it to line frames up with their input).
  bool run_without_host = true;
  FilterSettings filter;           // filter.rate_hz is overwritten with rate_hz
  ConstraintSettings constraints;  // every joint's; a command may change one joint's weight
  bool use_constraints = true;
  // Each sensor's heading error estimated through the hinges (estimator/heading_alignment.hpp;
  // on on the boards, board_loop_config.hpp; float only). A joint at constraint weight 0 is not
  // observed.
  bool heading_alignment = false;
  HeadingSettings heading;
  BoardIdentity board;
};

constexpr bool valid(const LoopConfig& c) {
  return c.rate_hz >= kMinRateHz && c.rate_hz <= kMaxRateHz && c.collect_fraction > 0.0f &&
         c.collect_fraction < 1.0f && c.diagnostics_every_frames > 0;
}

constexpr hal::TimeUs period_us(float rate_hz) {
  return static_cast<hal::TimeUs>(1e6f / rate_hz + 0.5f);
}

}  // namespace suitkf::firmware
