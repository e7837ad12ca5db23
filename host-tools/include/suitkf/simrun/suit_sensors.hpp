// What the suit's sensors report for a motion: each sensed segment's sensor through its own
// sensor model (sim::simulate_sensors), seeded per segment from the run's seed, so that the
// same seed and model give the same readings bit for bit, and changing one segment's model
// changes no other segment's readings.
#pragma once

#include <cstdint>
#include <vector>

#include "suitkf/sim/sensor_model.hpp"
#include "suitkf/simrun/resample.hpp"
#include "suitkf/simrun/suit_sensor_model.hpp"

namespace suitkf::simrun {

struct SuitReadings {
  // frames x suit segments; present is false for the segments without a sensor
  std::vector<std::vector<sim::SensorReading>> frames;
  std::vector<Eigen::Quaterniond> q_sensor_segment;  // per segment: the mounting drawn
  long dropped = 0;                                  // samples the model dropped on purpose
  long spikes = 0, twists = 0;
};

// truth: frames x suit segments at `rate_hz`.
SuitReadings simulate_suit_sensors(const OrientationSeq& truth, double rate_hz,
                                   const SuitSensorModel& model, uint64_t seed);

}  // namespace suitkf::simrun
