// The recording of data/suit reports each sensor's orientation and its gyro in frames that differ
// by a fixed rotation per sensor (its orientation output is not in the gyro's axes), so a filter
// that fuses both must first rotate the gyro into the orientation's frame. This finds that
// rotation from the data itself: the least-squares rotation (Kabsch) between the gyro and the
// body rate differentiated from consecutive quaternions.
#pragma once

#include <vector>

#include "suitkf/estimator/quaternion.hpp"
#include "suitkf/io/suit_recording.hpp"

namespace suitkf::io {

struct GyroAlignment {
  Quat<double> q_orientation_gyro{1, 0, 0, 0};  // maps gyro axes to the orientation's sensor axes
  double residual_unaligned_rad_s = 0;          // RMS |rate from q - gyro| before the fit
  double residual_aligned_rad_s = 0;            // and after
};

// One alignment per segment of the recording. The rate from quaternions between rows r and r+1
// is compared with the gyro of row r+1 (the best-correlated lag in this recording).
std::vector<GyroAlignment> fit_gyro_alignment(const SuitRecording& rec);

// Rotates every gyro sample into its orientation's frame.
void apply_gyro_alignment(const std::vector<GyroAlignment>& alignment, SuitRecording* rec);

}  // namespace suitkf::io
