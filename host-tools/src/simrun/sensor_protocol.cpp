#include "suitkf/simrun/sensor_protocol.hpp"

#include <cmath>

#include "suitkf/boards/suit_definition.hpp"
#include "suitkf/sensors/xbus.hpp"

namespace suitkf::simrun {
namespace {

long encode_xbus_frame(const std::vector<sim::SensorReading>& frame, uint32_t time_us,
                       std::vector<uint8_t>* out) {
  long messages = 0;
  for (int s = 0; s < boards::kSuitSegments && s < static_cast<int>(frame.size()); ++s) {
    const sim::SensorReading& r = frame[s];
    if (boards::kSuitSensorIds[s] == 0 || !r.present) continue;
    sensors::OrientationSample o;
    o.q_wxyz[0] = static_cast<float>(r.q_world_sensor.w());
    o.q_wxyz[1] = static_cast<float>(r.q_world_sensor.x());
    o.q_wxyz[2] = static_cast<float>(r.q_world_sensor.y());
    o.q_wxyz[3] = static_cast<float>(r.q_world_sensor.z());
    o.has_rate = r.has_rate;
    for (int i = 0; i < 3; ++i) o.rate_rad_s[i] = static_cast<float>(r.rate_sensor_rad_s[i]);
    o.has_timestamp = true;
    o.timestamp_us = time_us;
    uint8_t buf[64];
    const sensors::xbus::EncodeResult e =
        sensors::xbus::encode_mtdata2(o, buf, sizeof buf, false, boards::kSuitSensorIds[s]);
    if (e.status != sensors::DecodeStatus::kOk) return -1;
    out->insert(out->end(), buf, buf + e.size);
    ++messages;
  }
  return messages;
}

bool encode_xbus(const SuitReadings& readings, double rate_hz, uint32_t first_time_us,
                 SensorBytes* out, std::string* error) {
  for (size_t k = 0; k < readings.frames.size(); ++k) {
    const double t_us = first_time_us + k * 1e6 / rate_hz;
    const long n = encode_xbus_frame(readings.frames[k], static_cast<uint32_t>(std::llround(t_us)),
                                     &out->bytes);
    if (n < 0) {
      *error = "cannot encode the Xbus sample of frame " + std::to_string(k);
      return false;
    }
    out->messages += n;
    out->frame_ends.push_back(out->bytes.size());
  }
  return true;
}

}  // namespace

bool parse_sensor_protocol(const std::string& name, SensorProtocol* out) {
  if (name == "xbus") {
    *out = SensorProtocol::kXbus;
    return true;
  }
  return false;
}

bool encode_sensor_stream(SensorProtocol protocol, const SuitReadings& readings, double rate_hz,
                          uint32_t first_time_us, SensorBytes* out, std::string* error) {
  *out = SensorBytes{};
  switch (protocol) {
    case SensorProtocol::kXbus:
      return encode_xbus(readings, rate_hz, first_time_us, out, error);
  }
  *error = "unknown sensor protocol";
  return false;
}

bool encode_sensor_frame(SensorProtocol protocol, const std::vector<sim::SensorReading>& frame,
                         uint32_t time_us, std::vector<uint8_t>* out, std::string* error) {
  switch (protocol) {
    case SensorProtocol::kXbus:
      if (encode_xbus_frame(frame, time_us, out) >= 0) return true;
      *error = "cannot encode an Xbus sample";
      return false;
  }
  *error = "unknown sensor protocol";
  return false;
}

}  // namespace suitkf::simrun
