// The filter fed what broken sensors send: NaN, infinity, zero and non-unit quaternions, and
// bursts of outliers (wild orientations), on a real clip (CMU walk, data/mocap/cmu/02_01.bvh).
// Whatever comes in, nothing non-finite comes out, every covariance stays symmetric positive
// definite, and within one second of the fault ending the state is back within 1 degree of a
// clean run on the same input.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "suitkf/bvh/bvh.hpp"
#include "suitkf/edit/clip_filter.hpp"
#include "suitkf/estimator/skeleton_filter.hpp"

namespace suitkf {
namespace {

constexpr double kRate = 120.0;
constexpr int kFaultStart = 100;
constexpr int kFaultFrames = 24;      // 0.2 s
constexpr int kRecoveryFrames = 120;  // 1 s
constexpr int kCheckedFrames = 60;    // checked after the recovery second

struct Walk {
  bvh::Clip clip;
  std::vector<std::vector<Eigen::Quaterniond>> q_world;
  std::unique_ptr<BodyModel<kMaxSegments>> model = std::make_unique<BodyModel<kMaxSegments>>();
};

const Walk& walk() {
  static const Walk* w = [] {
    auto* out = new Walk;
    bvh::ParseResult r = bvh::read_file(std::string(SUITKF_DATA_DIR) + "/mocap/cmu/02_01.bvh");
    EXPECT_TRUE(r.ok()) << r.error.message;
    out->clip = r.clip;
    out->q_world = edit::clip_global_rotations(out->clip);
    EXPECT_EQ(edit::body_model_from_clip(out->clip, edit::ClipUnits{}, out->model.get()),
              Status::kOk);
    return out;
  }();
  return *w;
}

using Filter = SkeletonFilter<double, kMaxSegments>;
using Input = FrameInput<double, kMaxSegments>;

// What a fault does to one sample of the faulty segments in a faulty frame.
using Corrupt = void (*)(SensorSample<double>*, std::mt19937_64*);

void run(Filter* f, int frames, const std::vector<int>& faulty, Corrupt corrupt,
         std::vector<std::vector<Quat<double>>>* out) {
  const Walk& w = walk();
  std::mt19937_64 rng(7);
  auto in = std::make_unique<Input>();
  out->clear();
  for (int frame = 0; frame < frames; ++frame) {
    edit::frame_input_from_clip(w.clip, w.q_world[frame], frame, edit::ClipUnits{}, in.get());
    if (corrupt != nullptr && frame >= kFaultStart && frame < kFaultStart + kFaultFrames) {
      for (int s : faulty) corrupt(&in->sensors[s], &rng);
    }
    f->step(*in);
    std::vector<Quat<double>> q;
    for (int i = 0; i < f->count(); ++i) q.push_back(f->q_world_segment(i));
    out->push_back(q);
  }
}

bool covariance_ok(const Filter& f, int segment) {
  const Mat7<double> p = f.rotation_filter(segment).covariance();
  if (!p.allFinite()) return false;
  if ((p - p.transpose()).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + p.cwiseAbs().maxCoeff()))
    return false;
  const Eigen::SelfAdjointEigenSolver<Mat7<double>> eig(0.5 * (p + p.transpose()));
  return eig.eigenvalues().minCoeff() > 0.0;
}

// `visible_deg`: how far the fault must at least push the state off the clean run while it lasts
// (0: a fault the filter rejects outright), so that the test shows the fault really arrived.
void expect_fault_is_survived(Corrupt corrupt, const char* what, double visible_deg = 0) {
  const Walk& w = walk();
  FilterSettings settings;
  settings.rate_hz = static_cast<float>(kRate);
  const int frames = kFaultStart + kFaultFrames + kRecoveryFrames + kCheckedFrames;
  ASSERT_LE(frames, w.clip.frame_count);
  // The faults hit a whole limb: the right leg and foot (and the hips, the root).
  std::vector<int> faulty;
  for (int j = 0; j < w.model->count; ++j) {
    const std::string name = w.clip.joints[j].name;
    if (name == "Hips" || name.rfind("Right", 0) == 0) faulty.push_back(j);
  }
  auto clean_filter = std::make_unique<Filter>();
  auto faulty_filter = std::make_unique<Filter>();
  ASSERT_EQ(clean_filter->configure(w.model.get(), settings), Status::kOk);
  ASSERT_EQ(faulty_filter->configure(w.model.get(), settings), Status::kOk);
  std::vector<std::vector<Quat<double>>> clean, hit;
  run(clean_filter.get(), frames, faulty, nullptr, &clean);
  run(faulty_filter.get(), frames, faulty, corrupt, &hit);

  double worst_after_recovery = 0, worst_during = 0;
  for (int frame = 0; frame < frames; ++frame) {
    for (int i = 0; i < faulty_filter->count(); ++i) {
      ASSERT_TRUE(hit[frame][i].allFinite()) << what << ": frame " << frame << " segment " << i;
      const double off_deg = angle_between_rad(hit[frame][i], clean[frame][i]) * 180 / M_PI;
      if (frame >= kFaultStart && frame < kFaultStart + kFaultFrames) {
        worst_during = std::max(worst_during, off_deg);
      }
      if (frame >= kFaultStart + kFaultFrames + kRecoveryFrames) {
        worst_after_recovery = std::max(
            worst_after_recovery, angle_between_rad(hit[frame][i], clean[frame][i]) * 180 / M_PI);
      }
    }
  }
  for (int i = 0; i < faulty_filter->count(); ++i) {
    EXPECT_TRUE(covariance_ok(*faulty_filter, i)) << what << ": segment " << i;
  }
  EXPECT_LT(worst_after_recovery, 1.0) << what << ": degrees from the clean run 1 s after";
  EXPECT_GE(worst_during, visible_deg) << what << ": the fault did not reach the state";
}

TEST(FilterFaults, NaNQuaternions) {
  expect_fault_is_survived(
      [](SensorSample<double>* s, std::mt19937_64*) {
        s->q_world_sensor[1] = std::numeric_limits<double>::quiet_NaN();
      },
      "NaN");
}

TEST(FilterFaults, InfiniteQuaternions) {
  expect_fault_is_survived(
      [](SensorSample<double>* s, std::mt19937_64*) {
        s->q_world_sensor[0] = std::numeric_limits<double>::infinity();
      },
      "infinity");
}

TEST(FilterFaults, ZeroQuaternions) {
  expect_fault_is_survived([](SensorSample<double>* s,
                              std::mt19937_64*) { s->q_world_sensor = Quat<double>(0, 0, 0, 0); },
                           "zero");
}

TEST(FilterFaults, NonUnitQuaternions) {
  expect_fault_is_survived(
      [](SensorSample<double>* s, std::mt19937_64*) { s->q_world_sensor *= 1.7; }, "non-unit");
}

TEST(FilterFaults, NaNGyroRates) {
  expect_fault_is_survived(
      [](SensorSample<double>* s, std::mt19937_64*) {
        s->flags |= kHasRate;
        s->rate_sensor_rad_s = Vec3<double>(std::numeric_limits<double>::quiet_NaN(), 0, 0);
      },
      "NaN gyro");
}

TEST(FilterFaults, AbsurdGyroRates) {
  expect_fault_is_survived(
      [](SensorSample<double>* s, std::mt19937_64*) {
        s->flags |= kHasRate;
        s->rate_sensor_rad_s = Vec3<double>(1e30, -1e30, 5e3);
      },
      "absurd gyro", 5.0);
}

TEST(FilterFaults, ABurstOfWildOrientations) {
  expect_fault_is_survived(
      [](SensorSample<double>* s, std::mt19937_64* rng) {
        std::normal_distribution<double> n(0.0, 1.0);
        s->q_world_sensor = normalized(Quat<double>(n(*rng), n(*rng), n(*rng), n(*rng)));
      },
      "random orientations", 5.0);
}

TEST(FilterFaults, ADropoutOfAWholeLimb) {
  expect_fault_is_survived([](SensorSample<double>* s, std::mt19937_64*) { s->flags = 0; },
                           "dropout");
}

}  // namespace
}  // namespace suitkf
