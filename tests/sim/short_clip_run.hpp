// What the board simulations of tests/sim share: the short real CMU clip (02_03, 144 board frames)
// with 2 deg sensor noise and dropouts as the input, and the largest angle between two runs'
// output clips.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "suitkf/bvh/bvh_pose.hpp"
#include "suitkf/simrun/simulation.hpp"

namespace suitkf::simrun {

inline SimOptions short_clip_options(const std::string& board, const std::string& work) {
  SimOptions o;
  o.input = SUITKF_DATA_DIR "/mocap/cmu/02_03.bvh";
  o.board = board;
  o.model = uniform_sensor_model(*log::find_topology("suit23"), sim::SensorModelParams{});
  std::string error;
  EXPECT_TRUE(set_suit_sensor_param("noise_deg", "2", &o.model, &error)) << error;
  EXPECT_TRUE(set_suit_sensor_param("dropout_rate_hz", "0.5", &o.model, &error)) << error;
  o.seed = 11;
  o.log_path = work + "/" + board + ".skflog";
  o.run.work_dir = work;
  return o;
}

// Largest angle between the two runs' global joint rotations, over every frame, in degrees.
inline double max_output_difference_deg(const SimResult& a, const SimResult& b) {
  double max_rad = 0;
  for (int f = 0; f < a.out_clip.frame_count; ++f) {
    const auto ra = bvh::global_rotations(a.out_clip, f);
    const auto rb = bvh::global_rotations(b.out_clip, f);
    for (size_t j = 0; j < ra.size(); ++j)
      max_rad = std::max(max_rad, ra[j].angularDistance(rb[j]));
  }
  return max_rad * 180.0 / M_PI;
}

}  // namespace suitkf::simrun
