#include "suitkf/evaluation/accuracy_input.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "suitkf/bvh/bvh_pose.hpp"
#include "suitkf/metrics/clip_rotations.hpp"

namespace suitkf::evaluation {
namespace {

Quat<double> to_quat(const Eigen::Quaterniond& q) {
  return Quat<double>(q.w(), q.x(), q.y(), q.z());
}

// The bone's direction in the joint's frame (to its first child, or its end site), for twists.
Eigen::Vector3d bone_axis(const bvh::Clip& clip, int joint) {
  for (const bvh::Joint& j : clip.joints)
    if (j.parent == joint && j.offset.norm() > 1e-9) return j.offset.normalized();
  const bvh::Joint& self = clip.joints[joint];
  if (!self.end_sites.empty() && self.end_sites[0].norm() > 1e-9)
    return self.end_sites[0].normalized();
  return Eigen::Vector3d::UnitY();
}

Eigen::Quaterniond from_quat(const Quat<double>& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

constexpr double kRad = M_PI / 180.0;

}  // namespace

std::vector<NoiseLevel> default_noise_levels() {
  std::vector<NoiseLevel> out;
  for (double deg : {1.0, 3.0}) {
    NoiseLevel n;
    n.name = "sensor " + std::to_string(int(deg)) + " deg + spikes";
    n.model = NoiseModel::kSensorGlobal;
    n.noise_deg = deg;
    n.params.noise_deg = deg;
    n.params.spike_rate_hz = 0.1;
    n.params.spike_deg = 25.0;
    // Every filter gets the same orientations; only "ours, with the sensors' gyro" reads the
    // rates (turning the gyro on changes the random draws, so it is on for all).
    n.params.gyro = true;
    out.push_back(n);
  }
  for (double deg : {1.0, 3.0}) {
    NoiseLevel n;
    n.name = "joint " + std::to_string(int(deg)) + " deg + spikes";
    n.model = NoiseModel::kJointLocal;
    n.noise_deg = deg;
    n.joint.noise_deg = deg;
    out.push_back(n);
  }
  return out;
}

std::vector<uint8_t> capture_glitch_mask(const metrics::QuatSeq& truth, int joints) {
  const int frames = joints > 0 ? int(truth.size()) / joints : 0;
  std::vector<uint8_t> mask(truth.size(), 0);
  const auto at = [&](int f, int j) -> const Quat<double>& {
    return truth[size_t(f) * joints + j];
  };
  for (int j = 0; j < joints; ++j) {
    for (int a = 1; a < frames; ++a) {
      if (angle_between_rad(at(a - 1, j), at(a, j)) <= kMaxRotationPerStepRad) continue;
      for (int b = a + 1; b < frames && b <= a + kMaxGlitchFrames; ++b) {
        if (angle_between_rad(at(a - 1, j), at(b, j)) > kMaxRotationPerStepRad) continue;
        for (int f = a; f < b; ++f) mask[size_t(f) * joints + j] = 1;
        a = b;
        break;
      }
    }
  }
  return mask;
}

int cmu_subject(const std::string& name) {
  const size_t cut = name.find('_');
  if (cut == 0 || cut == std::string::npos || cut > 3) return -1;
  int subject = 0;
  for (size_t i = 0; i < cut; ++i) {
    if (name[i] < '0' || name[i] > '9') return -1;
    subject = subject * 10 + (name[i] - '0');
  }
  return subject;
}

bool load_clip_case(const std::string& data_dir, const std::string& name, ClipCase* out,
                    std::string* error) {
  bvh::ParseResult r = bvh::read_file(data_dir + "/mocap/cmu/" + name + ".bvh");
  if (!r.ok()) {
    *error = name + ".bvh:" + std::to_string(r.error.line) + ": " + r.error.message;
    return false;
  }
  bvh::Clip clip = std::move(r.clip);
  if (clip.frame_count < 3 || !(clip.frame_time_s > 0)) {
    *error = name + ".bvh: too short or no frame time";
    return false;
  }
  // Frame 0 of the CMU conversions is an artificial T-pose one frame away from the capture: the
  // filters get it, the truth starts after it.
  out->input = clip;
  clip.values.erase(clip.values.begin(), clip.values.begin() + clip.channel_count());
  clip.frame_count -= 1;
  out->name = name;
  out->subject = cmu_subject(name);
  out->model = std::make_unique<BodyModel<kMaxSegments>>();
  if (edit::body_model_from_clip(clip, edit::ClipUnits{}, out->model.get()) != Status::kOk) {
    *error = name + ".bvh: not a skeleton the estimator holds";
    return false;
  }
  out->parents.clear();
  for (const bvh::Joint& j : clip.joints) out->parents.push_back(j.parent);
  out->truth_local = metrics::clip_local_rotations(clip);
  out->truth_glitch = capture_glitch_mask(out->truth_local, int(clip.joints.size()));
  out->contacts = metrics::detect_contacts(clip, metrics::default_foot_joints(clip));
  out->truth = std::move(clip);
  return true;
}

baselines::OrientationTrack truth_track(const bvh::Clip& clip) {
  baselines::OrientationTrack t;
  t.segment_count = int(clip.joints.size());
  t.rate_hz = 1.0 / clip.frame_time_s;
  const double m = edit::ClipUnits{}.metres_per_unit;
  for (int f = 0; f < clip.frame_count; ++f) {
    for (const Eigen::Quaterniond& q : bvh::global_rotations(clip, f))
      t.q_world.push_back(to_quat(q));
    t.root_position_m.push_back(bvh::root_position(clip, f) * m);
  }
  return t;
}

baselines::OrientationTrack noisy_track(const bvh::Clip& clip, const sim::SensorModelParams& p,
                                        uint64_t seed) {
  baselines::OrientationTrack t = truth_track(clip);
  std::vector<sim::SensorSite> sites;
  for (int j = 0; j < t.segment_count; ++j) sites.push_back(sim::SensorSite{j, bone_axis(clip, j)});
  const sim::SensorStream s =
      sim::simulate_sensors(edit::clip_global_rotations(clip), sites, clip.frame_time_s, p, seed);
  t.present.assign(t.q_world.size(), 1);
  if (p.gyro) t.rate_rad_s.assign(t.q_world.size(), Vec3<double>::Zero());
  for (int f = 0; f < clip.frame_count; ++f) {
    for (int j = 0; j < t.segment_count; ++j) {
      const sim::SensorReading& r = s.readings[f][j];
      // q_world_segment = q_world_sensor q_sensor_segment: every filter gets segment orientations.
      t.at(f, j) = to_quat(r.q_world_sensor * s.q_sensor_segment[j]);
      t.present[t.index(f, j)] = r.present ? 1 : 0;
      if (p.gyro) {
        const Eigen::Vector3d w = s.q_sensor_segment[j].conjugate() * r.rate_sensor_rad_s;
        t.rate_rad_s[t.index(f, j)] = Vec3<double>(w.x(), w.y(), w.z());
      }
    }
  }
  return t;
}

baselines::OrientationTrack joint_noise_track(const bvh::Clip& clip, const JointNoiseParams& p,
                                              uint64_t seed) {
  baselines::OrientationTrack t = truth_track(clip);
  const metrics::QuatSeq local = metrics::clip_local_rotations(clip);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> white(0.0, p.noise_deg * kRad), axis(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const int n = t.segment_count;
  for (int f = 0; f < clip.frame_count; ++f) {
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d w(white(rng), white(rng), white(rng));
      Eigen::Quaterniond noise =
          w.norm() > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized()))
                       : Eigen::Quaterniond::Identity();
      if (uniform(rng) < p.spike_probability) {
        Eigen::Vector3d a(axis(rng), axis(rng), axis(rng));
        if (a.norm() < 1e-9) a = Eigen::Vector3d::UnitX();
        noise = Eigen::Quaterniond(Eigen::AngleAxisd(p.spike_deg * kRad, a.normalized())) * noise;
      }
      const Eigen::Quaterniond q_local = from_quat(local[size_t(f) * n + j]) * noise;
      const int parent = clip.joints[j].parent;
      // BVH lists a parent before its children, so its noisy orientation is already composed.
      const Eigen::Quaterniond q_world =
          parent < 0 ? q_local : from_quat(t.at(f, parent)) * q_local;
      t.at(f, j) = to_quat(q_world.normalized());
    }
  }
  return t;
}

baselines::OrientationTrack noisy_input(const bvh::Clip& clip, const NoiseLevel& noise,
                                        uint64_t seed) {
  return noise.model == NoiseModel::kJointLocal ? joint_noise_track(clip, noise.joint, seed)
                                                : noisy_track(clip, noise.params, seed);
}

baselines::OrientationTrack drop_leading_frames(const baselines::OrientationTrack& t, int frames) {
  baselines::OrientationTrack out = t;
  const int drop = std::min(frames, t.frame_count());
  const auto cut = [&](auto& v, size_t per_frame) {
    if (v.empty()) return;
    v.erase(v.begin(), v.begin() + long(size_t(drop) * per_frame));
  };
  const size_t n = size_t(t.segment_count);
  cut(out.q_world, n);
  cut(out.present, n);
  cut(out.rate_rad_s, n);
  cut(out.root_position_m, 1);
  return out;
}

metrics::QuatSeq local_rotations(const baselines::OrientationTrack& t,
                                 const std::vector<int>& parents) {
  metrics::QuatSeq out(t.q_world.size());
  for (int f = 0; f < t.frame_count(); ++f)
    for (int j = 0; j < t.segment_count; ++j) {
      const int p = j < int(parents.size()) ? parents[j] : -1;
      out[t.index(f, j)] = p < 0 ? t.at(f, j) : multiply(conjugate(t.at(f, p)), t.at(f, j));
    }
  return out;
}

bvh::Clip clip_from_track(const bvh::Clip& like, const baselines::OrientationTrack& t,
                          const std::vector<int>& parents) {
  bvh::Clip out = like;
  const metrics::QuatSeq local = local_rotations(t, parents);
  const double m = edit::ClipUnits{}.metres_per_unit;
  for (int f = 0; f < out.frame_count && f < t.frame_count(); ++f) {
    for (int j = 0; j < t.segment_count && j < int(out.joints.size()); ++j) {
      const Quat<double>& q = local[t.index(f, j)];
      bvh::set_local_rotation(out, f, j, Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
    }
    if (f < int(t.root_position_m.size())) bvh::set_root_position(out, f, t.root_position_m[f] / m);
  }
  return out;
}

}  // namespace suitkf::evaluation
