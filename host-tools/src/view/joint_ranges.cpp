#include "suitkf/view/joint_ranges.hpp"

#include <algorithm>
#include <cmath>

#include "suitkf/estimator/topologies/cmu31.hpp"
#include "suitkf/estimator/topologies/cmu31_joints.hpp"
#include "suitkf/estimator/topologies/suit23.hpp"
#include "suitkf/estimator/topologies/suit23_joints.hpp"
#include "suitkf/metrics/motion_metrics.hpp"

namespace suitkf::view {
namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

Quat<double> quat_at(const std::vector<double>& q, int joint) {
  const size_t k = static_cast<size_t>(joint) * 4;
  return Quat<double>(q[k], q[k + 1], q[k + 2], q[k + 3]);
}

}  // namespace

std::vector<JointSpec> known_joint_ranges(const std::string& topology, int joint_count) {
  const JointSpec* table = nullptr;
  int count = 0;
  if (topology == "suit23") {
    table = topologies::kSuit23Joints;
    count = topologies::kSuit23Count;
  } else if (topology == "cmu31") {
    table = topologies::kCmu31Joints;
    count = topologies::kCmu31Count;
  }
  if (table == nullptr || count != joint_count) return {};
  return std::vector<JointSpec>(table, table + count);
}

std::vector<JointViolation> joint_violations(const Skeleton& skeleton,
                                             const std::vector<double>& q_world) {
  std::vector<JointViolation> out;
  const int n = static_cast<int>(skeleton.joints.size());
  if (static_cast<int>(skeleton.ranges.size()) != n || q_world.size() != size_t(n) * 4) return out;
  for (int j = 0; j < n; ++j) {
    const int p = skeleton.joints[j].parent;
    const Quat<double> q_world_joint = quat_at(q_world, j);
    const Quat<double> local =
        p < 0 ? q_world_joint : multiply(conjugate(quat_at(q_world, p)), q_world_joint);
    const Vec3<double> w = metrics::rotation_vector(local.normalized());
    const JointSpec& spec = skeleton.ranges[j];
    double worst_deg = 0;
    for (int a = 0; a < spec.dof && a < 3; ++a) {
      const double angle = w.dot(Vec3<double>(spec.axes[a][0], spec.axes[a][1], spec.axes[a][2]));
      const double excess =
          std::max(spec.min_angle_rad[a] - angle, angle - spec.max_angle_rad[a]) * kDegPerRad;
      worst_deg = std::max(worst_deg, excess);
    }
    if (worst_deg > kRangeToleranceDeg) out.push_back(JointViolation{j, worst_deg});
  }
  return out;
}

}  // namespace suitkf::view
