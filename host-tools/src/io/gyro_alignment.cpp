#include "suitkf/io/gyro_alignment.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace suitkf::io {
namespace {

Quat<double> orientation(const SuitRecording::Sample& s) {
  return Quat<double>(s.q_wxyz[0], s.q_wxyz[1], s.q_wxyz[2], s.q_wxyz[3]).normalized();
}

Vec3<double> gyro(const SuitRecording::Sample& s) {
  return Vec3<double>(s.gyr_rad_s[0], s.gyr_rad_s[1], s.gyr_rad_s[2]);
}

// Body rate between two orientations dt apart, with the sign of the step nearest identity.
Vec3<double> rate_between(const Quat<double>& a, const Quat<double>& b, double dt) {
  Quat<double> d = multiply(conjugate(a), b);
  if (d[0] < 0) d = -d;
  const double n = d.tail<3>().norm();
  const double angle = 2.0 * std::atan2(n, d[0]);
  return n > 0 ? Vec3<double>(d.tail<3>() * (angle / n / dt)) : Vec3<double>::Zero();
}

}  // namespace

std::vector<GyroAlignment> fit_gyro_alignment(const SuitRecording& rec) {
  std::vector<GyroAlignment> out(rec.segment_count());
  const int rows = rec.row_count();
  for (int seg = 0; seg < rec.segment_count(); ++seg) {
    // A segment without gyro columns keeps the identity (its zero rates rotate to zero).
    if (size_t(seg) < rec.has_gyro.size() && !rec.has_gyro[size_t(seg)]) continue;
    std::vector<Vec3<double>> rate_q, rate_g;
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    for (int r = 0; r + 1 < rows; ++r) {
      const double dt = rec.time_s[r + 1] - rec.time_s[r];
      if (!(dt > 0)) continue;
      rate_q.push_back(
          rate_between(orientation(rec.at(r, seg)), orientation(rec.at(r + 1, seg)), dt));
      rate_g.push_back(gyro(rec.at(r + 1, seg)));
      h += rate_g.back() * rate_q.back().transpose();
    }
    // Kabsch: the rotation R minimising sum |rate_q - R rate_g|^2.
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() > 0 ? 1.0 : -1.0;
    const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
    double before = 0, after = 0;
    for (size_t i = 0; i < rate_q.size(); ++i) {
      before += (rate_q[i] - rate_g[i]).squaredNorm();
      after += (rate_q[i] - r * rate_g[i]).squaredNorm();
    }
    const double n = rate_q.empty() ? 1.0 : double(rate_q.size());
    const Eigen::Quaterniond q(r);
    out[seg].q_orientation_gyro = Quat<double>(q.w(), q.x(), q.y(), q.z());
    out[seg].residual_unaligned_rad_s = std::sqrt(before / n);
    out[seg].residual_aligned_rad_s = std::sqrt(after / n);
  }
  return out;
}

void apply_gyro_alignment(const std::vector<GyroAlignment>& alignment, SuitRecording* rec) {
  for (int r = 0; r < rec->row_count(); ++r) {
    for (int seg = 0; seg < rec->segment_count() && seg < int(alignment.size()); ++seg) {
      SuitRecording::Sample& s = rec->samples[size_t(r) * rec->segment_names.size() + seg];
      const Vec3<double> g = rotate(alignment[seg].q_orientation_gyro, gyro(s));
      for (int k = 0; k < 3; ++k) s.gyr_rad_s[k] = g[k];
    }
  }
}

}  // namespace suitkf::io
