// suitkf bench soak for a few simulated seconds (the hour is a benchmark: docs/reliability.md).
// With the boards' settings: every frame the device produced is in the log or counted missing,
// exactly the frames the link lost are missing, the device kept its rate, every silent sensor's
// segment was flagged. With the joint constraints off, every fault's error is back within a
// degree of the clean run within a second of its end; with them on it takes longer after
// dropouts (an estimator matter, measured and bounded here).
#include <gtest/gtest.h>

#include "suitkf/soak/soak_run.hpp"

namespace suitkf::soak {
namespace {

SoakOptions short_run(bool constraints) {
  SoakOptions o;
  o.seconds = 40;
  o.rate_hz = 240;
  o.seed = 7;
  o.mean_gap_s = 4;  // a fault every few seconds
  o.constraints = constraints;
  return o;
}

void expect_accounted_at_rate(const SoakReport& r, double seconds) {
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.frames_sent, static_cast<uint64_t>(seconds * 240));
  EXPECT_TRUE(r.accounted());
  EXPECT_GT(r.frames_lost_on_link, 0u);
  EXPECT_TRUE(r.log_verified);
  EXPECT_EQ(r.log_poses + r.log_missed, r.frames_sent);
  EXPECT_EQ(r.overruns, 0u);
  EXPECT_NEAR(r.measured_rate_hz_min, 240.0, 0.5);
  EXPECT_NEAR(r.measured_rate_hz_max, 240.0, 0.5);
  EXPECT_EQ(r.dropout_frames_not_flagged, 0u);
  EXPECT_GT(r.garbage_bytes, 0u);
  EXPECT_GE(r.episodes, 8u);
}

// Fails if XbusBusSource counts a late sample as its sensor's answer (a sensor can stay one
// instant behind after a byte fault; docs/reliability.md).
TEST(Soak, WithoutConstraintsEveryFaultIsRecoveredWithinASecond) {
  const SoakReport r = run_soak(short_run(false));
  std::printf("%s", format_soak_text(r).c_str());
  expect_accounted_at_rate(r, 40);
  EXPECT_EQ(r.recovered, r.episodes);
  for (const EpisodeFigures& e : r.episode_figures) {
    EXPECT_LE(e.recovery_s, 1.0) << fault_name(e.kind) << " at " << e.start_s << " s for "
                                 << e.length_s << " s: " << e.excursion_deg << " deg";
  }
  EXPECT_LT(r.error_after_1s_max_deg, 1.0);
}

TEST(Soak, WithTheBoardsSettingsEveryFrameIsAccountedForAndErrorsStayBounded) {
  const SoakReport r = run_soak(short_run(true));
  std::printf("%s", format_soak_text(r).c_str());
  expect_accounted_at_rate(r, 40);
  for (const EpisodeFigures& e : r.episode_figures) {
    EXPECT_LT(e.excursion_deg, 60.0) << fault_name(e.kind) << " at " << e.start_s << " s";
  }
}

// The same regression (a byte fault at 33.8 s took 6.1 s to recover from).
TEST(Soak, WithTheBoardsSettingsByteFaultsAreRecoveredWithin2_5s) {
  const SoakReport r = run_soak(short_run(true));
  for (const EpisodeFigures& e : r.episode_figures) {
    // Byte-level faults cost a sample here and there: back within a degree within 2.5 s.
    const bool dropout = e.kind == FaultKind::kDropSegment || e.kind == FaultKind::kDropLimb ||
                         e.kind == FaultKind::kDropAll;
    if (!dropout) {
      EXPECT_TRUE(e.recovered) << fault_name(e.kind) << " at " << e.start_s << " s";
      EXPECT_LE(e.recovery_s, 2.5) << fault_name(e.kind) << " at " << e.start_s << " s";
    }
  }
}

// The schedule is the seed's: two runs of one seed give the same figures.
TEST(Soak, IsDeterministic) {
  SoakOptions o;
  o.seconds = 12;
  o.seed = 3;
  o.mean_gap_s = 3.5;
  o.verify_log = false;
  const SoakReport a = run_soak(o), b = run_soak(o);
  EXPECT_EQ(a.frames_lost, b.frames_lost);
  EXPECT_EQ(a.episodes, b.episodes);
  EXPECT_EQ(a.max_excursion_deg, b.max_excursion_deg);
  EXPECT_EQ(a.bus_lost_samples, b.bus_lost_samples);
}

}  // namespace
}  // namespace suitkf::soak
