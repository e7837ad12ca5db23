#include "suitkf/logbench/suit_feed_source.hpp"

#include <cmath>

#include "suitkf/log/known_topologies.hpp"
#include "suitkf/simrun/clip_input.hpp"
#include "suitkf/simrun/sensor_protocol.hpp"
#include "suitkf/simrun/suit_sensor_model.hpp"

namespace suitkf::logbench {

constexpr double kFirstSampleTimeS = 1.0;  // the sensors' clock at frame 0

bool SuitFeedSource::load(const std::string& clip_path, double rate_hz, uint64_t seed,
                          std::string* error) {
  simrun::ClipInput input;
  if (!simrun::load_clip_input(clip_path, rate_hz, 1, &input, error)) return false;
  const log::KnownTopology* suit = log::find_topology("suit23");
  const simrun::SuitSensorModel model =
      simrun::uniform_sensor_model(*suit, sim::SensorModelParams{});
  readings_ = simrun::simulate_suit_sensors(input.truth_board, rate_hz, model, seed);
  rate_hz_ = rate_hz;
  sensors_ = 0;
  for (int s = 0; s < suit->count; ++s) sensors_ += suit->segments[s].has_sensor;
  if (readings_.frames.size() < 2) {
    *error = clip_path + ": too short";
    return false;
  }
  return true;
}

bool SuitFeedSource::frame(uint64_t k, std::vector<uint8_t>* out, std::string* error) const {
  const uint64_t n = readings_.frames.size();
  const uint64_t cycle = 2 * (n - 1);  // forwards, then backwards: no jump at the turn
  uint64_t i = k % cycle;
  if (i >= n) i = cycle - i;
  const double t_us = (kFirstSampleTimeS + static_cast<double>(k) / rate_hz_) * 1e6;
  // SampleTimeFine wraps as the sensors' own 32-bit clock does.
  const auto time_us = static_cast<uint32_t>(static_cast<uint64_t>(std::llround(t_us)));
  return simrun::encode_sensor_frame(simrun::SensorProtocol::kXbus, readings_.frames[i], time_us,
                                     out, error);
}

}  // namespace suitkf::logbench
