// The real suit recording of data/suit as the byte stream an Xbus sensor bus would carry: every
// row becomes one MTData2 message (SampleTimeFine, quaternion, rate of turn) per recorded sensor
// that the suit (boards::kSuit) has a sensor for, tagged with that sensor's BID. The recording's
// gyros are first rotated into their orientation's axes (io::fit_gyro_alignment; without it,
// fusing them pulls the filter tens of degrees off, docs/results.md).
//
// Mapping: io::suit23_segment_for names each recorded IMU's segment. The recording's lower_back
// IMU sits on L3, which carries no sensor in the suit, so it is left out; the suit's two
// shoulder sensors have no recorded data and stay silent: the loop predicts those segments and
// flags them every frame, which is the missing-sensor path on real data.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace suitkf::firmware_test {

struct SuitStreamOptions {
  int first_row = 0;
  int frames = 300;
  // Optional dropout: the sensor of this segment sends nothing for rows [from, to).
  int dropout_segment = -1;
  int dropout_from = 0;
  int dropout_to = 0;
};

struct SuitStream {
  std::vector<uint8_t> bytes;
  int frames = 0;
  int sensors_per_frame = 0;
};

// false with *error set if the recording cannot be read.
bool make_suit_stream(const std::string& csv_path, const SuitStreamOptions& options,
                      SuitStream* out, std::string* error);

}  // namespace suitkf::firmware_test
