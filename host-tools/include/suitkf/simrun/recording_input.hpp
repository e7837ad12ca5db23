// The simulation's input from the real suit recording of data/suit (SUIT.csv, io::SuitRecording):
// each recorded IMU's orientation taken as the orientation of the suit segment it sits on, by the
// mapping the firmware's QEMU tests use (io::suit23_segment_for; the lower-back IMU sits on L3,
// which carries no sensor, so it is left out, and the suit's two shoulder sensors have no data and
// stay silent), resampled to the board's rate. There is no ground truth: the sensor model runs on
// these orientations (by default without added noise) and the figures compare raw with filtered.
#pragma once

#include <string>

#include "suitkf/simrun/clip_input.hpp"

namespace suitkf::simrun {

// True for a path the simulator reads as a suit recording (it ends in .csv).
bool is_suit_recording(const std::string& path);

// Rows [first_row, first_row + rows) (rows 0: to the end). False with *error ("FILE:LINE: ...").
bool load_recording_input(const std::string& path, double board_rate_hz, int first_row, int rows,
                          ClipInput* out, std::string* error);

}  // namespace suitkf::simrun
