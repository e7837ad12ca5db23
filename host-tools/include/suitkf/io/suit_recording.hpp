// Loader for the real sensor-suit recording of data/suit (qmt_fullbody_16imu_100hz.csv; its
// README.md describes the columns).
//
// Host-side code: allocates freely; errors are values (nothing throws). Format:
//   line 1: "t" followed by <segment>.<field> for the fields qw,qx,qy,qz (required),
//           gyr_x,gyr_y,gyr_z and acc_x,acc_y,acc_z (each triple optional, whole or absent) of
//           every segment, in any column order (docs/recording_format.md);
//   line 2..: one row per sample, comma-separated decimal numbers, all finite.
// Line endings LF or CRLF; blank lines are ignored; line numbers in errors are 1-based.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace suitkf::io {

struct SuitRecording {
  std::vector<std::string> segment_names;  // in the order of their first column in the header
  std::vector<double> time_s;              // per row
  struct Sample {
    double q_wxyz[4];     // q_world_sensor, scalar first, as recorded (not renormalised)
    double gyr_rad_s[3];  // sensor frame
    double acc_m_s2[3];   // sensor frame
  };
  std::vector<Sample> samples;  // row-major: samples[row * segment_count() + seg]
  // Per segment: 1 when the recording has its gyro / accelerometer columns (else those fields
  // of its samples are zero).
  std::vector<uint8_t> has_gyro, has_acc;

  int segment_count() const { return static_cast<int>(segment_names.size()); }
  int row_count() const { return static_cast<int>(time_s.size()); }
  const Sample& at(int row, int seg) const {
    return samples[static_cast<size_t>(row) * segment_names.size() + static_cast<size_t>(seg)];
  }
  // Index of a segment by name, -1 if absent.
  int segment_index(const std::string& name) const;
};

struct LoadError {
  int line = 0;  // 1-based; 0 when the file could not be opened
  std::string message;
};

// Reads the file at `path` into *out (cleared first). On failure returns false, fills *err (if
// not null) and leaves *out empty.
bool load_suit_recording(const std::string& path, SuitRecording* out, LoadError* err);
// The same parser on text already in memory.
bool parse_suit_recording(const std::string& text, SuitRecording* out, LoadError* err);

// Index into topologies::kSuit23 of the segment a recording's sensor sits on (hip -> Pelvis,
// lower_back -> L3, upper_back -> T8, head -> Head, upper_arm_left -> LeftUpperArm,
// forearm_left -> LeftForeArm, hand_left -> LeftHand, upper_leg_left -> LeftUpperLeg,
// lower_leg_left -> LeftLowerLeg, foot_left -> LeftFoot, and the same for _right); -1 if none.
int suit23_segment_for(const std::string& qmt_name);

}  // namespace suitkf::io
