#include "suitkf/simrun/clip_input.hpp"

#include <cmath>

#include "suitkf/calibration/wearer_facing.hpp"
#include "suitkf/estimator/topologies/suit23.hpp"

namespace suitkf::simrun {

std::string clip_name(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

void loop_clip(bvh::Clip* clip, int first_frame, double seconds) {
  const int n = clip->frame_count - first_frame;
  const int want = static_cast<int>(std::ceil(seconds / clip->frame_time_s));
  if (n < 2 || want <= n) return;
  const size_t channels = static_cast<size_t>(clip->channel_count());
  const int period = 2 * (n - 1);
  std::vector<double> values(clip->values.begin(),
                             clip->values.begin() + static_cast<long>(first_frame * channels));
  values.reserve(static_cast<size_t>(first_frame + want) * channels);
  for (int k = 0; k < want; ++k) {
    const int m = k % period;
    const double* frame = clip->frame(first_frame + (m < n ? m : period - m));
    values.insert(values.end(), frame, frame + channels);
  }
  clip->values = std::move(values);
  clip->frame_count = first_frame + want;
}

bool load_clip_input(const std::string& path, double board_rate_hz, int first_frame, ClipInput* out,
                     std::string* error, bool align_hinges, double loop_s) {
  bvh::ParseResult r = bvh::read_file(path);
  if (!r.ok()) {
    *error = path + ":" + std::to_string(r.error.line) + ": " + r.error.message;
    return false;
  }
  ClipInput in;
  in.clip = std::move(r.clip);
  if (!(in.clip.frame_time_s > 0) || first_frame < 0 || in.clip.frame_count < first_frame + 3) {
    *error =
        path + ": needs a frame time and at least " + std::to_string(first_frame + 3) + " frames";
    return false;
  }
  if (!sim::retarget_to_suit23(in.clip, &in.map, error, align_hinges)) {
    *error = path + ": " + *error;
    return false;
  }
  if (loop_s > 0) loop_clip(&in.clip, first_frame, loop_s);
  in.first_frame = first_frame;
  in.clip_rate_hz = 1.0 / in.clip.frame_time_s;
  in.board_rate_hz = board_rate_hz;
  OrientationSeq truth = sim::suit_truth(in.clip, in.map);
  truth.erase(truth.begin(), truth.begin() + first_frame);
  const int frames = static_cast<int>(truth.size());
  in.truth_board = resample(truth, in.clip_rate_hz, board_rate_hz,
                            resampled_count(frames, in.clip_rate_hz, board_rate_hz));
  *out = std::move(in);
  return true;
}

int prepend_calibration_pose(ClipInput* input, double hold_s, double turn_s) {
  if (input->truth_board.empty()) return 0;
  const std::vector<Eigen::Quaterniond> first = input->truth_board.front();
  // At rest every clip joint is world-aligned, so each segment is at its frame change; the
  // wearer stands facing where the clip begins (the pelvis's heading).
  input->wearer_facing_rad = calibration::heading_about_vertical(
      Eigen::Vector3d::UnitZ(), first[0] * Eigen::Vector3d::UnitZ());
  const Eigen::Quaterniond facing(
      Eigen::AngleAxisd(input->wearer_facing_rad, Eigen::Vector3d::UnitY()));
  std::vector<Eigen::Quaterniond> rest = input->map.q_joint_segment;
  rest.resize(first.size(), Eigen::Quaterniond::Identity());
  for (Eigen::Quaterniond& q : rest) q = facing * q;
  const int hold = static_cast<int>(hold_s * input->board_rate_hz + 0.5);
  const int turn = static_cast<int>(turn_s * input->board_rate_hz + 0.5);
  OrientationSeq prefix(hold, rest);
  // The wearer turns each joint, not each segment in the world: the joints' rotations (each
  // segment's relative to its parent) are interpolated and composed down the suit's chain, so
  // that a knee or an elbow stays a hinge on the way (a world-space slerp per segment turns the
  // forearm off the elbow's axis while the arm comes down).
  const auto local = [](const std::vector<Eigen::Quaterniond>& world, size_t s) {
    const int parent = topologies::kSuit23[s].parent;
    return parent == kNoParent ? world[s] : world[size_t(parent)].conjugate() * world[s];
  };
  for (int f = 1; f <= turn; ++f) {
    const double u = double(f) / double(turn + 1);
    const double smooth = u * u * (3.0 - 2.0 * u);
    std::vector<Eigen::Quaterniond> frame(first.size());
    for (size_t s = 0; s < first.size(); ++s) {  // parents come before their children
      const Eigen::Quaterniond joint = local(rest, s).slerp(smooth, local(first, s));
      const int parent = topologies::kSuit23[s].parent;
      frame[s] = (parent == kNoParent ? joint : frame[size_t(parent)] * joint).normalized();
    }
    prefix.push_back(frame);
  }
  input->truth_board.insert(input->truth_board.begin(), prefix.begin(), prefix.end());
  return static_cast<int>(prefix.size());
}

}  // namespace suitkf::simrun
