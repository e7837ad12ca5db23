// The delete-one-block jackknife both joint fits use (axis_fit.hpp, sensor_hinge_fit.hpp): a take
// split into kJackknifeBlocks consecutive blocks, a 3x3 statistic summed per block, its mean over
// the take and over the take without each block; the standard error of a direction estimated
// from each of those (Kuensch, Annals of Statistics 17(3), 1989).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "suitkf/calibration/axis_fit.hpp"

namespace suitkf::calibration {

class BlockMeans {
 public:
  explicit BlockMeans(int frames) : frames_(frames) {
    for (Eigen::Matrix3d& m : sum_) m.setZero();
  }
  void add(int frame, const Eigen::Matrix3d& value) {
    const int b = static_cast<int>(int64_t(frame) * kJackknifeBlocks / frames_);
    sum_[b] += value;
    ++count_[b];
    total_ += value;
  }
  Eigen::Matrix3d mean() const { return total_ / frames_; }
  Eigen::Matrix3d mean_without(int block) const {
    return (total_ - sum_[block]) / double(frames_ - count_[block]);
  }

 private:
  int frames_;
  std::array<Eigen::Matrix3d, kJackknifeBlocks> sum_;
  std::array<int, kJackknifeBlocks> count_{};
  Eigen::Matrix3d total_ = Eigen::Matrix3d::Zero();
};

using LeaveOneOut = std::array<Eigen::Vector3d, kJackknifeBlocks>;

// The jackknife standard error (deg) of a unit vector from its delete-one-block estimates.
inline double jackknife_error_deg(const LeaveOneOut& estimates) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& d : estimates) mean += d / kJackknifeBlocks;
  double spread = 0;
  for (const Eigen::Vector3d& d : estimates) spread += (d - mean).squaredNorm();
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  return std::sqrt(spread * (kJackknifeBlocks - 1) / double(kJackknifeBlocks)) * kDeg;
}

}  // namespace suitkf::calibration
