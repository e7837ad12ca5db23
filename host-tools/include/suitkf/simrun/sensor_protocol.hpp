// The sensors' readings as the bytes their protocol puts on the wire, in time order. One
// protocol today: "xbus", several Xsens sensors on one UART, one MTData2 message per sensor and
// sample (SampleTimeFine, quaternion, and the rate of turn when the model has a gyro), each
// tagged with its sensor's bus id (boards::kSuitSensorIds), the bus the boards' firmware reads
// (docs/firmware.md). Another protocol goes into encode_sensor_stream's switch.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/simrun/suit_sensors.hpp"

namespace suitkf::simrun {

enum class SensorProtocol { kXbus };

// "xbus" -> kXbus; false for a protocol this simulator cannot speak.
bool parse_sensor_protocol(const std::string& name, SensorProtocol* out);

struct SensorBytes {
  std::vector<uint8_t> bytes;
  long messages = 0;
  std::vector<size_t> frame_ends;  // frame k's messages end at bytes[frame_ends[k]]
};

// readings.frames[k] is sampled at first_time_us + k / rate_hz. False with *error if a reading
// cannot be encoded.
bool encode_sensor_stream(SensorProtocol protocol, const SuitReadings& readings, double rate_hz,
                          uint32_t first_time_us, SensorBytes* out, std::string* error);

// One frame's readings (suit segments) sampled at time_us, appended to *out (a live stream's
// frame at a time).
bool encode_sensor_frame(SensorProtocol protocol, const std::vector<sim::SensorReading>& frame,
                         uint32_t time_us, std::vector<uint8_t>* out, std::string* error);

}  // namespace suitkf::simrun
