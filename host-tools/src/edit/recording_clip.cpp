#include "suitkf/edit/recording_clip.hpp"

#include <algorithm>

#include "suitkf/bvh/bvh_pose.hpp"
#include "suitkf/log/log_export.hpp"

namespace suitkf::edit {
namespace {

double median_step(const std::vector<double>& t) {
  std::vector<double> steps;
  for (size_t k = 1; k < t.size(); ++k)
    if (t[k] > t[k - 1]) steps.push_back(t[k] - t[k - 1]);
  if (steps.empty()) return 0;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

}  // namespace

bool recording_to_clip(const RecordingOnSuit& in, bvh::Clip* out, std::string* error) {
  const io::SuitRecording& rec = *in.recording;
  const log::KnownTopology& suit = *in.suit;
  if (int(in.sensor_of_segment.size()) != suit.count) {
    *error = "the sensor map does not match the suit's segments";
    return false;
  }
  const double dt = median_step(rec.time_s);
  if (rec.row_count() < 2 || !(dt > 0)) {
    *error = "the recording needs at least two rows with increasing times";
    return false;
  }
  if (in.calibration != nullptr && in.calibration->count != suit.count) {
    *error = "the calibration is for another number of segments";
    return false;
  }
  bvh::Clip clip = log::suit_skeleton(suit);
  clip.frame_time_s = dt;
  clip.frame_count = rec.row_count();
  clip.values.assign(size_t(clip.frame_count) * clip.channel_count(), 0.0);
  std::vector<Eigen::Quaterniond> mounting(size_t(suit.count), Eigen::Quaterniond::Identity());
  if (in.calibration != nullptr)
    for (int i = 0; i < suit.count; ++i) {
      const float* m = in.calibration->mounting[i];
      mounting[size_t(i)] = Eigen::Quaterniond(m[0], m[1], m[2], m[3]).normalized();
    }
  std::vector<Eigen::Quaterniond> world(size_t(suit.count));
  for (int f = 0; f < clip.frame_count; ++f) {
    if (f > 0)  // from the previous frame's angles, so that the Euler channels stay unwrapped
      std::copy(clip.frame(f - 1), clip.frame(f - 1) + clip.channel_count(), clip.frame(f));
    for (int i = 0; i < suit.count; ++i) {
      const int sensor = in.sensor_of_segment[size_t(i)];
      const int parent = suit.segments[i].parent;
      if (sensor >= 0) {
        const double* q = rec.at(f, sensor).q_wxyz;
        world[size_t(i)] =
            (in.q_model_recording * Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized() *
             mounting[size_t(i)])
                .normalized();
      } else {
        world[size_t(i)] = parent >= 0 ? world[size_t(parent)] : Eigen::Quaterniond::Identity();
      }
      const Eigen::Quaterniond local =
          parent < 0 ? world[size_t(i)] : world[size_t(parent)].conjugate() * world[size_t(i)];
      bvh::set_local_rotation(clip, f, i, local);
    }
    bvh::set_root_position(clip, f, Eigen::Vector3d::Zero());
  }
  *out = std::move(clip);
  return true;
}

std::vector<JointSpec> calibrated_joints(const JointSpec* table, int count,
                                         const firmware::CalibrationRecord* calibration) {
  std::vector<JointSpec> joints(table, table + count);
  if (calibration == nullptr) return joints;
  for (int i = 0; i < count && i < calibration->count; ++i) {
    JointSpec& joint = joints[size_t(i)];
    if (joint.dof != 1 && joint.dof != 2) continue;
    for (int axis = 0; axis < joint.dof; ++axis) {
      const float* a = calibration->axes[i][axis];
      if (a[0] == 0 && a[1] == 0 && a[2] == 0) continue;  // not recorded
      for (int k = 0; k < 3; ++k) joint.axes[axis][k] = a[k];
    }
  }
  return joints;
}

}  // namespace suitkf::edit
