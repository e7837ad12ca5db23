// The simulator's sensor model against the definition of each of its effects.
#include "suitkf/sim/sensor_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace suitkf::sim {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kDt = 1.0 / 240.0;

// Two segments turning smoothly about different axes.
std::vector<std::vector<Eigen::Quaterniond>> truth(int frames) {
  std::vector<std::vector<Eigen::Quaterniond>> q(frames);
  for (int f = 0; f < frames; ++f) {
    const double t = f * kDt;
    q[f] = {Eigen::Quaterniond(Eigen::AngleAxisd(0.8 * std::sin(2 * t), Eigen::Vector3d::UnitY())),
            Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * t, Eigen::Vector3d(1, 1, 0).normalized()))};
  }
  return q;
}

const std::vector<SensorSite> kSites = {{0, Eigen::Vector3d::UnitY()},
                                        {1, Eigen::Vector3d::UnitX()}};

SensorModelParams clean() {
  SensorModelParams p;
  p.noise_deg = 0;
  p.quantization_bits = 0;
  return p;
}

// Angle between the reading mapped back to the segment and the truth at frame `f_truth`.
double error_deg(const SensorStream& s, const std::vector<std::vector<Eigen::Quaterniond>>& q,
                 int f, int site, int f_truth) {
  const Eigen::Quaterniond seg = s.readings[f][site].q_world_sensor * s.q_sensor_segment[site];
  return seg.angularDistance(q[f_truth][kSites[site].segment]) * kRadToDeg;
}

TEST(SensorModel, SameSeedSameReadingsOtherSeedOtherReadings) {
  const auto q = truth(200);
  SensorModelParams p;
  p.noise_deg = 1;
  p.mounting_deg = 10;
  p.spike_rate_hz = 5;
  const SensorStream a = simulate_sensors(q, kSites, kDt, p, 7);
  const SensorStream b = simulate_sensors(q, kSites, kDt, p, 7);
  const SensorStream c = simulate_sensors(q, kSites, kDt, p, 8);
  int differ = 0;
  for (int f = 0; f < 200; ++f) {
    for (int s = 0; s < 2; ++s) {
      EXPECT_EQ(a.readings[f][s].q_world_sensor.coeffs(), b.readings[f][s].q_world_sensor.coeffs());
      differ +=
          a.readings[f][s].q_world_sensor.coeffs() != c.readings[f][s].q_world_sensor.coeffs();
    }
  }
  EXPECT_GT(differ, 390);
}

TEST(SensorModel, MountingIsUndoneByItsOwnRotationAndHasItsMagnitude) {
  const auto q = truth(50);
  SensorModelParams p = clean();
  p.mounting_deg = 30;
  const SensorStream s = simulate_sensors(q, kSites, kDt, p, 1);
  for (int site = 0; site < 2; ++site) {
    EXPECT_NEAR(
        s.q_sensor_segment[site].angularDistance(Eigen::Quaterniond::Identity()) * kRadToDeg, 30.0,
        1e-9);
    for (int f = 0; f < 50; ++f) EXPECT_LT(error_deg(s, q, f, site, f), 1e-9);
  }
}

TEST(SensorModel, WhiteNoiseHasTheStatedSpread) {
  const auto q = truth(4000);
  SensorModelParams p = clean();
  p.noise_deg = 2;
  const SensorStream s = simulate_sensors(q, kSites, kDt, p, 3);
  double sum_sq = 0;
  for (int f = 0; f < 4000; ++f) sum_sq += std::pow(error_deg(s, q, f, 0, f), 2);
  // Per-axis sigma in 3 axes: the angle's RMS is sigma * sqrt(3).
  EXPECT_NEAR(std::sqrt(sum_sq / 4000), 2 * std::sqrt(3.0), 0.1);
}

TEST(SensorModel, LatencyDelaysTheTruth) {
  const auto q = truth(100);
  SensorModelParams p = clean();
  p.latency_s = 3 * kDt;
  const SensorStream s = simulate_sensors(q, kSites, kDt, p, 1);
  for (int f = 3; f < 100; ++f) EXPECT_LT(error_deg(s, q, f, 1, f - 3), 1e-6);
  EXPECT_GT(error_deg(s, q, 50, 1, 50), 0.1);
}

TEST(SensorModel, SpikesTwistsAndDropoutsComeAtTheirRatesWithTheirShapes) {
  const int frames = 24000;  // 100 s
  const auto q = truth(frames);
  SensorModelParams p = clean();
  p.spike_rate_hz = 2;
  p.spike_deg = 25;
  p.twist_rate_hz = 0.5;
  p.twist_deg = 40;
  p.twist_duration_s = 0.1;
  p.dropout_rate_hz = 1;
  p.dropout_duration_s = 0.05;
  const SensorStream s = simulate_sensors(q, kSites, kDt, p, 11);
  int spikes = 0, twist_starts = 0, dropped = 0;
  for (int f = 0; f < frames; ++f) {
    const SensorReading& r = s.readings[f][0];
    const bool twist = r.faults & kFaultTwist;
    if ((r.faults & kFaultSpike) && !twist) {
      ++spikes;
      EXPECT_NEAR(error_deg(s, q, f, 0, f), 25.0, 1e-6);
    }
    if (twist && !(r.faults & kFaultSpike)) {
      // About the segment's long axis, in the segment frame.
      const Eigen::Quaterniond seg = r.q_world_sensor * s.q_sensor_segment[0];
      const Eigen::AngleAxisd d(q[f][0].conjugate() * seg);
      EXPECT_NEAR(d.angle() * kRadToDeg, 40.0, 1e-6);
      EXPECT_NEAR(std::abs(d.axis().dot(Eigen::Vector3d::UnitY())), 1.0, 1e-9);
      if (f == 0 || !(s.readings[f - 1][0].faults & kFaultTwist)) ++twist_starts;
    }
    if (!r.present) ++dropped;
  }
  EXPECT_NEAR(spikes, 200, 45);          // 2 /s over 100 s, Poisson: +-3 sigma
  EXPECT_NEAR(twist_starts, 50, 22);     // 0.5 /s, overlaps merge a few
  EXPECT_NEAR(dropped / 12.0, 100, 30);  // 1 /s of 12 frames each
}

TEST(SensorModel, QuantisationPutsComponentsOnTheGrid) {
  const auto q = truth(20);
  SensorModelParams p;
  p.quantization_bits = 14;
  const SensorStream s = simulate_sensors(q, kSites, kDt, p, 1);
  for (const auto& frame : s.readings) {
    for (const SensorReading& r : frame) {
      for (int k = 0; k < 4; ++k) {
        const double scaled = r.q_world_sensor.coeffs()[k] * 16384.0;
        EXPECT_EQ(scaled, std::round(scaled));
      }
    }
  }
}

TEST(SensorModel, NoiselessGyroIntegratesToTheOrientation) {
  const auto q = truth(480);
  SensorModelParams p = clean();
  p.gyro = true;
  p.gyro_noise_rad_s = 0;
  p.mounting_deg = 20;
  const SensorStream s = simulate_sensors(q, kSites, kDt, p, 5);
  Eigen::Quaterniond integrated = s.readings[0][1].q_world_sensor;
  for (int f = 1; f < 480; ++f) {
    const Eigen::Vector3d w = s.readings[f][1].rate_sensor_rad_s * kDt;
    integrated = integrated * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized()));
  }
  EXPECT_LT(integrated.angularDistance(s.readings[479][1].q_world_sensor) * kRadToDeg, 1e-6);
}

// The heading error turns the reading about the world's vertical only: the world-frame turn from
// the clean reading to the erred one is about +Y, and its angle is the heading error.
double heading_turn_deg(const SensorReading& clean, const SensorReading& erred) {
  const Eigen::Quaterniond d = erred.q_world_sensor * clean.q_world_sensor.conjugate();
  const Eigen::AngleAxisd aa(d.w() < 0 ? Eigen::Quaterniond(-d.coeffs()) : d);
  if (aa.angle() < 1e-9) return 0;
  EXPECT_GT(std::abs(aa.axis().y()), 1 - 1e-9) << "a turn about the vertical only";
  return aa.angle() * (aa.axis().y() > 0 ? 1 : -1) * kRadToDeg;
}

TEST(SensorModel, AHeadingOffsetIsAConstantTurnAboutTheVerticalWithinItsBound) {
  const auto q = truth(100);
  SensorModelParams p = clean();
  const SensorStream base = simulate_sensors(q, kSites, kDt, p, 3);
  p.heading_offset_deg = 30;
  const SensorStream off = simulate_sensors(q, kSites, kDt, p, 3);
  for (int s = 0; s < 2; ++s) {
    const double first = heading_turn_deg(base.readings[0][s], off.readings[0][s]);
    EXPECT_LE(std::abs(first), 30.0);
    EXPECT_GT(std::abs(first), 0.0);
    for (int f = 1; f < 100; ++f)
      EXPECT_NEAR(heading_turn_deg(base.readings[f][s], off.readings[f][s]), first, 1e-6);
  }
}

TEST(SensorModel, AHeadingWalkGrowsAsTheSquareRootOfTime) {
  // 400 sensors on one still segment: the RMS heading after t seconds is w sqrt(t).
  const int frames = int(25.0 / kDt);
  std::vector<std::vector<Eigen::Quaterniond>> q(frames, {Eigen::Quaterniond::Identity()});
  const std::vector<SensorSite> sites(400, {0, Eigen::Vector3d::UnitY()});
  SensorModelParams p = clean();
  p.heading_walk_deg_per_sqrt_s = 0.3;
  const SensorStream s = simulate_sensors(q, sites, kDt, p, 11);
  double sq = 0;
  for (int k = 0; k < 400; ++k) {
    SensorReading still;
    const double h = heading_turn_deg(still, s.readings[frames - 1][k]);
    sq += h * h;
  }
  EXPECT_NEAR(std::sqrt(sq / 400), 0.3 * std::sqrt(25.0), 0.3 * 5 * 0.12);  // 400 draws: 4 % sd
}

TEST(SensorModel, AScheduledDisturbanceRampsInHoldsAndRampsOut) {
  const int frames = int(8.0 / kDt);
  std::vector<std::vector<Eigen::Quaterniond>> q(frames, {Eigen::Quaterniond::Identity()});
  const std::vector<SensorSite> sites = {{0, Eigen::Vector3d::UnitY()}};
  SensorModelParams p = clean();
  p.heading_disturbance_at_s = 2;
  p.heading_disturbance_s = 4;
  p.heading_disturbance_ramp_s = 1;
  p.heading_disturbance_deg = 30;
  const SensorStream s = simulate_sensors(q, sites, kDt, p, 5);
  const SensorReading still;
  auto at = [&](double t) { return heading_turn_deg(still, s.readings[int(t / kDt)][0]); };
  EXPECT_NEAR(at(1.9), 0, 1e-9);
  EXPECT_NEAR(std::abs(at(2.5)), 15, 0.2);  // half way up the ramp
  EXPECT_NEAR(std::abs(at(4.0)), 30, 1e-6);
  EXPECT_NEAR(std::abs(at(5.5)), 15, 0.2);
  EXPECT_NEAR(at(6.1), 0, 1e-9);
  EXPECT_TRUE(s.readings[int(4.0 / kDt)][0].faults & kFaultHeadingDisturbance);
  EXPECT_FALSE(s.readings[int(1.0 / kDt)][0].faults & kFaultHeadingDisturbance);
}

// The heading's own generator: switching it on leaves every other error's draws as they were.
TEST(SensorModel, AHeadingErrorChangesNoOtherDraw) {
  const auto q = truth(200);
  SensorModelParams p;
  p.noise_deg = 1;
  p.spike_rate_hz = 5;
  p.quantization_bits = 0;
  const SensorStream a = simulate_sensors(q, kSites, kDt, p, 7);
  p.heading_offset_deg = 20;
  const SensorStream b = simulate_sensors(q, kSites, kDt, p, 7);
  for (int s = 0; s < 2; ++s) {
    const double first = heading_turn_deg(a.readings[0][s], b.readings[0][s]);
    for (int f = 0; f < 200; ++f) {
      EXPECT_EQ(a.readings[f][s].faults, b.readings[f][s].faults);
      // A spike turns the erred reading about its own random axis, after the heading.
      if (a.readings[f][s].faults & kFaultSpike) continue;
      EXPECT_NEAR(heading_turn_deg(a.readings[f][s], b.readings[f][s]), first, 0.01);
    }
  }
}

TEST(SensorModelFile, RoundTripsAndReportsTheBadLine) {
  SensorModelParams p;
  p.noise_deg = 1.25;
  p.gyro = true;
  p.quantization_bits = 12;
  SensorModelParams back;
  std::string error;
  ASSERT_TRUE(parse_sensor_model(format_sensor_model(p), &back, &error)) << error;
  EXPECT_EQ(format_sensor_model(back), format_sensor_model(p));
  ASSERT_TRUE(parse_sensor_model("# comment\n\nspike-rate-hz = 3  # dashes too\n", &back, &error));
  EXPECT_EQ(back.spike_rate_hz, 3);
  EXPECT_FALSE(parse_sensor_model("noise_deg = 1\nnoise_dB = 2\n", &back, &error));
  EXPECT_EQ(error, "line 2: unknown sensor-model parameter 'noise_dB'");
  EXPECT_FALSE(parse_sensor_model("noise_deg = -1\n", &back, &error));
  EXPECT_EQ(error.rfind("line 1: noise_deg", 0), 0u) << error;
  EXPECT_FALSE(parse_sensor_model("noise_deg 1\n", &back, &error));
  EXPECT_FALSE(parse_sensor_model("gyro = maybe\n", &back, &error));
}

// Found by fuzz_sensor_model: a NUL byte inside a value ended the number there, so
// "twist_duration_s = 0.1<NUL><NUL>01" was read as 0.1 instead of being rejected.
TEST(SensorModelFile, RejectsAValueWithANulByteInIt) {
  using namespace std::string_literals;
  SensorModelParams p;
  std::string error;
  EXPECT_FALSE(
      parse_sensor_model("spike_deg = 30\ntwist_duration_s = 0.1\0\0"s + "01\n", &p, &error));
  EXPECT_EQ(error.rfind("line 2: twist_duration_s", 0), 0u) << error;
  EXPECT_EQ(p.twist_duration_s, SensorModelParams{}.twist_duration_s);
  for (const std::string& value : {"1\0"s, "1\0x"s, "0\0"s + "5"}) {
    EXPECT_FALSE(set_sensor_param("noise_deg", value, &p, &error)) << value.size() << " bytes";
  }
  EXPECT_FALSE(set_sensor_param("quantization_bits", "8\0"s + "1", &p, &error));
  EXPECT_EQ(p.noise_deg, SensorModelParams{}.noise_deg);
  EXPECT_EQ(p.quantization_bits, SensorModelParams{}.quantization_bits);
}

}  // namespace
}  // namespace suitkf::sim
