#include "host_run/suit_stream.hpp"

#include <cmath>

#include "suitkf/boards/suit_definition.hpp"
#include "suitkf/io/gyro_alignment.hpp"
#include "suitkf/io/suit_recording.hpp"
#include "suitkf/sensors/xbus.hpp"

namespace suitkf::firmware_test {

bool make_suit_stream(const std::string& csv_path, const SuitStreamOptions& options,
                      SuitStream* out, std::string* error) {
  io::SuitRecording rec;
  io::LoadError err;
  if (!io::load_suit_recording(csv_path, &rec, &err)) {
    *error = csv_path + ":" + std::to_string(err.line) + ": " + err.message;
    return false;
  }
  io::apply_gyro_alignment(io::fit_gyro_alignment(rec), &rec);
  if (options.first_row < 0 || options.frames <= 0 ||
      options.first_row + options.frames > rec.row_count()) {
    *error = "the recording has " + std::to_string(rec.row_count()) + " rows";
    return false;
  }
  std::vector<int> bid(rec.segment_count(), 0);
  std::vector<int> segment(rec.segment_count(), -1);
  int sensors = 0;
  for (int s = 0; s < rec.segment_count(); ++s) {
    segment[s] = io::suit23_segment_for(rec.segment_names[s]);
    if (segment[s] >= 0) bid[s] = boards::kSuitSensorIds[segment[s]];
    sensors += bid[s] != 0;
  }
  out->bytes.clear();
  out->frames = options.frames;
  out->sensors_per_frame = sensors;
  for (int r = options.first_row; r < options.first_row + options.frames; ++r) {
    for (int s = 0; s < rec.segment_count(); ++s) {
      if (bid[s] == 0) continue;
      const int row = r - options.first_row;
      if (segment[s] == options.dropout_segment && row >= options.dropout_from &&
          row < options.dropout_to) {
        continue;
      }
      const io::SuitRecording::Sample& in = rec.at(r, s);
      sensors::OrientationSample o;
      for (int k = 0; k < 4; ++k) o.q_wxyz[k] = static_cast<float>(in.q_wxyz[k]);
      o.has_rate = true;
      for (int k = 0; k < 3; ++k) o.rate_rad_s[k] = static_cast<float>(in.gyr_rad_s[k]);
      o.has_timestamp = true;
      // SampleTimeFine: 10 kHz ticks of the recording's own time base.
      o.timestamp_us = static_cast<uint32_t>(std::lround(rec.time_s[r] * 1e4)) * 100u;
      uint8_t buf[64];
      const auto e =
          sensors::xbus::encode_mtdata2(o, buf, sizeof buf, false, static_cast<uint8_t>(bid[s]));
      if (e.status != sensors::DecodeStatus::kOk) {
        *error = "cannot encode row " + std::to_string(r);
        return false;
      }
      out->bytes.insert(out->bytes.end(), buf, buf + e.size);
    }
  }
  return true;
}

}  // namespace suitkf::firmware_test
