// Tests for suitkf::bvh (host-tools/src/bvh). Real data: the CMU clips in data/mocap/cmu (see
// data/mocap/README.md for their source and frame counts).
#include "suitkf/bvh/bvh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "suitkf/bvh/bvh_pose.hpp"

namespace suitkf::bvh {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct ShippedClip {
  const char* file;
  int frames;
};
// Frame counts from data/mocap/README.md.
const ShippedClip kShipped[] = {{"02_01.bvh", 344}, {"07_01.bvh", 317}, {"02_06.bvh", 2236},
                                {"02_03.bvh", 174}, {"02_04.bvh", 484}, {"02_05.bvh", 1855}};

std::string cmu_path(const char* file) {
  return std::string(SUITKF_DATA_DIR) + "/mocap/cmu/" + file;
}

std::string slurp(const std::string& path) {
  std::string out;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    char buf[65536];
    size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof(buf), f)) > 0) out.append(buf, n);
    std::fclose(f);
  }
  return out;
}

std::string to_lf(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c != '\r') out.push_back(c);
  }
  return out;
}

std::string to_crlf(const std::string& s) {
  std::string out;
  for (char c : to_lf(s)) {
    if (c == '\n') out.push_back('\r');
    out.push_back(c);
  }
  return out;
}

// Angle of the rotation between two unit quaternions, radians.
double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

void expect_same_clip(const Clip& a, const Clip& b, double tol) {
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (size_t j = 0; j < a.joints.size(); ++j) {
    const Joint& x = a.joints[j];
    const Joint& y = b.joints[j];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.parent, y.parent);
    EXPECT_EQ(x.channels, y.channels) << x.name;
    EXPECT_EQ(x.first_channel, y.first_channel) << x.name;
    EXPECT_LE((x.offset - y.offset).cwiseAbs().maxCoeff(), tol) << x.name;
    ASSERT_EQ(x.end_sites.size(), y.end_sites.size()) << x.name;
    for (size_t e = 0; e < x.end_sites.size(); ++e) {
      EXPECT_LE((x.end_sites[e] - y.end_sites[e]).cwiseAbs().maxCoeff(), tol) << x.name;
    }
  }
  EXPECT_EQ(a.frame_count, b.frame_count);
  EXPECT_NEAR(a.frame_time_s, b.frame_time_s, tol);
  ASSERT_EQ(a.values.size(), b.values.size());
  double worst = 0.0;
  for (size_t i = 0; i < a.values.size(); ++i) {
    worst = std::max(worst, std::abs(a.values[i] - b.values[i]));
  }
  EXPECT_LE(worst, tol);
}

// Lines numbered for the malformed-input cases below.
const char* const kSmall[] = {
    "HIERARCHY",                                                                 // 1
    "ROOT Hips",                                                                 // 2
    "{",                                                                         // 3
    "\tOFFSET 0 0 0",                                                            // 4
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation",  // 5
    "\tJOINT Spine",                                                             // 6
    "\t{",                                                                       // 7
    "\t\tOFFSET 0 1 0",                                                          // 8
    "\t\tCHANNELS 3 Zrotation Xrotation Yrotation",                              // 9
    "\t\tEnd Site",                                                              // 10
    "\t\t{",                                                                     // 11
    "\t\t\tOFFSET 0 1 0",                                                        // 12
    "\t\t}",                                                                     // 13
    "\t}",                                                                       // 14
    "}",                                                                         // 15
    "MOTION",                                                                    // 16
    "Frames: 2",                                                                 // 17
    "Frame Time: 0.01",                                                          // 18
    "1 2 3 4 5 6 7 8 9",                                                         // 19
    "1 2 3 4 5 6 7 8 9",                                                         // 20
};
constexpr int kSmallLines = static_cast<int>(sizeof(kSmall) / sizeof(kSmall[0]));

// kSmall with line `line` (1-based) replaced, or cut after line -line if line < 0.
std::string small(int line = 0, const std::string& replacement = "") {
  std::string out;
  for (int i = 1; i <= kSmallLines; ++i) {
    if (line < 0 && i > -line) break;
    out += (i == line) ? replacement : std::string(kSmall[i - 1]);
    out += "\n";
  }
  return out;
}

TEST(BvhParse, EveryShippedCmuClipParsesWith31Joints96ChannelsAndTheDocumentedFrameCount) {
  for (const ShippedClip& s : kShipped) {
    SCOPED_TRACE(s.file);
    const ParseResult r = read_file(cmu_path(s.file));
    ASSERT_TRUE(r.ok()) << r.error.line << ": " << r.error.message;
    const Clip& c = r.clip;
    EXPECT_EQ(c.joints.size(), 31u);
    EXPECT_EQ(c.channel_count(), 96);
    EXPECT_EQ(c.frame_count, s.frames);
    EXPECT_EQ(c.values.size(), static_cast<size_t>(s.frames) * 96u);
    EXPECT_NEAR(c.frame_time_s, 0.0083333, 1e-12);
    EXPECT_EQ(c.joints[0].name, "Hips");
    EXPECT_EQ(c.joints[0].parent, -1);
    const std::vector<Channel> hips = {Channel::kXposition, Channel::kYposition,
                                       Channel::kZposition, Channel::kZrotation,
                                       Channel::kYrotation, Channel::kXrotation};
    EXPECT_EQ(c.joints[0].channels, hips);
    int running = 0;
    for (size_t j = 0; j < c.joints.size(); ++j) {
      EXPECT_EQ(c.joints[j].first_channel, running);
      running += static_cast<int>(c.joints[j].channels.size());
      if (j > 0) {
        EXPECT_LT(c.joints[j].parent, static_cast<int>(j));
        EXPECT_EQ(c.joints[j].channels.size(), 3u) << c.joints[j].name;
      }
    }
    // Frame 0 is the converter's T-pose: root position then zero rotations for the hips.
    EXPECT_EQ(c.frame(0)[3], 0.0);
    EXPECT_NE(c.frame(c.frame_count - 1), nullptr);
    EXPECT_EQ(c.frame(c.frame_count), nullptr);
    EXPECT_EQ(c.frame(-1), nullptr);
  }
}

TEST(BvhParse, CmuHierarchyHasTheDocumentedJointsAndEndSites) {
  const ParseResult r = read_file(cmu_path("02_01.bvh"));
  ASSERT_TRUE(r.ok());
  const Clip& c = r.clip;
  auto find = [&](const std::string& name) {
    for (size_t j = 0; j < c.joints.size(); ++j) {
      if (c.joints[j].name == name) return static_cast<int>(j);
    }
    return -1;
  };
  const int toe = find("LeftToeBase");
  ASSERT_GE(toe, 0);
  EXPECT_EQ(c.joints[static_cast<size_t>(toe)].parent, find("LeftFoot"));
  ASSERT_EQ(c.joints[static_cast<size_t>(toe)].end_sites.size(), 1u);
  EXPECT_NEAR(c.joints[static_cast<size_t>(toe)].end_sites[0].z(), 1.11249, 1e-12);
  EXPECT_EQ(c.joints[static_cast<size_t>(find("LThumb"))].parent, find("LeftHand"));
  EXPECT_EQ(c.joints[static_cast<size_t>(find("Head"))].parent, find("Neck1"));
  EXPECT_NEAR(c.joints[static_cast<size_t>(find("LeftLeg"))].offset.y(), -7.13576, 1e-12);
}

TEST(BvhParse, CrlfAndLfTextsGiveIdenticalClips) {
  for (const ShippedClip& s : kShipped) {
    SCOPED_TRACE(s.file);
    const std::string text = slurp(cmu_path(s.file));
    ASSERT_FALSE(text.empty());
    const ParseResult lf = parse(to_lf(text));
    const ParseResult crlf = parse(to_crlf(text));
    ASSERT_TRUE(lf.ok()) << lf.error.message;
    ASSERT_TRUE(crlf.ok()) << crlf.error.message;
    expect_same_clip(lf.clip, crlf.clip, 0.0);
  }
}

TEST(BvhParse, AcceptsTabsSpacesAnyChannelOrderEndSitesBracesOnOneLineAndNoFinalNewline) {
  const std::string text =
      "HIERARCHY  \r\n"
      "ROOT root {   \r\n"
      " OFFSET 1 2 3\t\r\n"
      "\t\tCHANNELS 3 Zposition xrotation Yposition  \r\n"
      "  JOINT a\n"
      "  {\n"
      "    OFFSET +0.5 -.25 1e-3\n"
      "    CHANNELS 0\n"
      "    End Site { OFFSET 0 0 1 }\n"
      "    End Site\n"
      "    {\n"
      "      OFFSET 0 0 2\n"
      "    }\n"
      "  }\n"
      "  JOINT b { OFFSET 0 0 0 }\n"  // no CHANNELS at all
      "  JOINT c\n"
      "  {\n"
      "    OFFSET 0 0 0\n"
      "    CHANNELS 1 Yrotation\n"
      "  }\n"
      "}\n"
      "\n"
      "MOTION\n"
      "Frame Time: 0.5\n"
      "Frames: 2\n"
      "1 2 3 4\n"
      "\n"
      "\t5   6\t7 8   ";  // trailing whitespace, no newline
  const ParseResult r = parse(text);
  ASSERT_TRUE(r.ok()) << r.error.line << ": " << r.error.message;
  const Clip& c = r.clip;
  ASSERT_EQ(c.joints.size(), 4u);
  EXPECT_EQ(c.channel_count(), 4);
  EXPECT_EQ(c.joints[0].channels,
            (std::vector<Channel>{Channel::kZposition, Channel::kXrotation, Channel::kYposition}));
  EXPECT_EQ(c.joints[1].parent, 0);
  EXPECT_EQ(c.joints[1].end_sites.size(), 2u);
  EXPECT_EQ(c.joints[1].offset, Eigen::Vector3d(0.5, -0.25, 1e-3));
  EXPECT_EQ(c.joints[2].channels.size(), 0u);
  EXPECT_EQ(c.joints[3].first_channel, 3);
  EXPECT_EQ(c.frame_count, 2);
  EXPECT_EQ(c.frame_time_s, 0.5);
  EXPECT_EQ(c.values, (std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(root_position(c, 1), Eigen::Vector3d(0, 7, 5));  // Z = 5, Y = 7, no X channel
}

TEST(BvhParse, ZeroFramesIsAValidClip) {
  const ParseResult r = parse(small(17, "Frames: 0").substr(0, small(-18).size()));
  ASSERT_TRUE(r.ok()) << r.error.line << ": " << r.error.message;
  EXPECT_EQ(r.clip.frame_count, 0);
  EXPECT_TRUE(r.clip.values.empty());
}

struct Malformed {
  const char* what;
  std::string text;
  int line;
  const char* message_part;
};

TEST(BvhParse, MalformedInputsReportTheExactLineAndAClearMessage) {
  std::string no_final_newline = small(-19);
  no_final_newline.pop_back();
  const std::vector<Malformed> cases = {
      {"empty text", "", 1, "expected HIERARCHY"},
      {"missing HIERARCHY", small(1, "ROOT Hips"), 1, "expected HIERARCHY"},
      {"unknown keyword in a joint", small(8, "\t\tBOGUS 0 1 0"), 8, "unknown keyword 'BOGUS'"},
      {"unknown keyword after the frame header", small(18, "Frame Rate: 120"), 18,
       "unknown keyword"},
      {"misspelled End Site", small(10, "\t\tEnd Sight"), 10, "End Site"},
      {"missing '}' before MOTION", small(14, ""), 16, "missing '}' for joint 'Hips'"},
      {"missing '}' at end of file", small(-12), 12, "missing '}' for the End Site"},
      {"extra '}'", small(15, "} }"), 15, "unmatched '}'"},
      {"stray '{'", small(8, "\t\t{"), 8, "unexpected '{'"},
      {"CHANNELS lists fewer names than its count", small(9, "CHANNELS 3 Zrotation Xrotation"), 9,
       "lists only 2"},
      {"CHANNELS lists more names than its count",
       small(9, "CHANNELS 2 Zrotation Xrotation Yrotation"), 9, "lists more than 2"},
      {"CHANNELS count above 6", small(9, "CHANNELS 7 Zrotation Xrotation Yrotation"), 9, "0..6"},
      {"CHANNELS count negative", small(9, "CHANNELS -1"), 9, "0..6"},
      {"CHANNELS count not an integer", small(9, "CHANNELS three"), 9, "not an integer"},
      {"unknown channel name", small(9, "CHANNELS 3 Zrotation Wrotation Yrotation"), 9,
       "unknown channel 'Wrotation'"},
      {"channel listed twice", small(9, "CHANNELS 3 Zrotation Zrotation Yrotation"), 9,
       "listed twice"},
      {"OFFSET with two numbers", small(8, "OFFSET 0 1"), 8, "OFFSET needs 3 numbers"},
      {"OFFSET with four numbers", small(8, "OFFSET 0 1 2 3"), 8, "more than 3"},
      {"non-numeric OFFSET", small(8, "OFFSET 0 abc 0"), 8, "'abc' is not a number"},
      {"non-finite OFFSET", small(12, "OFFSET 0 inf 0"), 12, "not finite"},
      {"joint without OFFSET", small(8, ""), 14, "has no OFFSET"},
      {"non-numeric frame value", small(20, "1 2 3 4 5 x 7 8 9"), 20, "'x' is not a number"},
      {"number with trailing garbage", small(19, "1 2 3 4 5 6 7 8 9.0.1"), 19, "not a number"},
      {"NaN frame value", small(19, "1 2 nan 4 5 6 7 8 9"), 19, "not finite"},
      {"infinite frame value", small(20, "1 2 3 4 5 6 7 8 -inf"), 20, "not finite"},
      {"frame value overflowing a double", small(19, "1 2 3 4 1e999 6 7 8 9"), 19,
       "outside the range"},
      {"NaN frame time", small(18, "Frame Time: nan"), 18, "not finite"},
      {"frame line with too few values", small(19, "1 2 3 4 5 6 7 8"), 19, "has 8 values"},
      {"frame line with too many values", small(20, "1 2 3 4 5 6 7 8 9 10"), 20, "has 10 values"},
      {"fewer frame lines than Frames:", small(17, "Frames: 3"), 20, "file ends after 2"},
      {"fewer frame lines, no final newline", no_final_newline, 19, "file ends after 1"},
      {"more frame lines than Frames:", small(17, "Frames: 1"), 20, "more frame lines"},
      {"duplicate joint name", small(6, "\tJOINT Hips"), 6, "duplicate joint name 'Hips'"},
      {"second ROOT", small(16, "ROOT Other"), 16, "second ROOT"},
      {"negative frame count", small(17, "Frames: -1"), 17, "negative frame count"},
      {"frame count not an integer", small(17, "Frames: 2.5"), 17, "not an integer"},
      {"missing MOTION", small(-15), 15, "expected MOTION"},
      {"missing Frame Time", small(-17), 17, "expected 'Frame Time:'"},
      {"ROOT without a name", small(2, "ROOT"), 2, "needs a name"},
  };
  for (const Malformed& m : cases) {
    for (bool crlf : {false, true}) {
      SCOPED_TRACE(std::string(m.what) + (crlf ? " (CRLF)" : " (LF)"));
      const ParseResult r = parse(crlf ? to_crlf(m.text) : m.text);
      ASSERT_FALSE(r.ok());
      EXPECT_EQ(r.error.line, m.line) << r.error.message;
      EXPECT_NE(r.error.message.find(m.message_part), std::string::npos) << r.error.message;
      EXPECT_TRUE(r.clip.joints.empty());
    }
  }
}

TEST(BvhParse, TheUnmodifiedSmallClipParses) {
  const ParseResult r = parse(small());
  ASSERT_TRUE(r.ok()) << r.error.line << ": " << r.error.message;
  EXPECT_EQ(r.clip.channel_count(), 9);
}

TEST(BvhParse, ReadFileReportsAnUnopenableFileAtLineZeroNamingThePath) {
  const std::string path = std::string(SUITKF_DATA_DIR) + "/no/such/file.bvh";
  const ParseResult r = read_file(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error.line, 0);
  EXPECT_NE(r.error.message.find(path), std::string::npos);
}

TEST(BvhParse, TruncatedAndMutatedInputsNeverCrash) {
  const std::string text = small();
  for (size_t n = 0; n <= text.size(); ++n) {
    const ParseResult r = parse(std::string_view(text).substr(0, n));
    if (!r.ok()) {
      EXPECT_GE(r.error.line, 1);
      EXPECT_LE(r.error.line, kSmallLines);
    }
  }
  std::mt19937 rng(7);
  const char alphabet[] = "{}\n\r\t -+.e0123456789ROOTJOINTEndSiteOFFSETCHANNELS:\0";
  for (int iter = 0; iter < 20000; ++iter) {
    std::string t = text;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const size_t at = rng() % t.size();
      switch (rng() % 3) {
        case 0:
          t[at] = alphabet[rng() % (sizeof(alphabet) - 1)];
          break;
        case 1:
          t.erase(at, 1 + rng() % 8);
          break;
        default:
          t.insert(at, 1, alphabet[rng() % (sizeof(alphabet) - 1)]);
      }
      if (t.empty()) t = "x";
    }
    const ParseResult r = parse(t);
    if (!r.ok()) {
      EXPECT_GE(r.error.line, 1);
      EXPECT_FALSE(r.error.message.empty());
    } else {
      EXPECT_EQ(r.clip.values.size(),
                static_cast<size_t>(r.clip.frame_count) * r.clip.channel_count());
    }
  }
}

TEST(BvhWrite, WriteThenParseReproducesEveryShippedClip) {
  for (const ShippedClip& s : kShipped) {
    SCOPED_TRACE(s.file);
    const ParseResult r = read_file(cmu_path(s.file));
    ASSERT_TRUE(r.ok());
    const std::string text = write(r.clip);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.find('\r'), std::string::npos);
    const ParseResult back = parse(text);
    ASSERT_TRUE(back.ok()) << back.error.line << ": " << back.error.message;
    expect_same_clip(r.clip, back.clip, 1e-6);
    expect_same_clip(r.clip, back.clip, 0.0);  // shortest round-trip formatting is exact
  }
}

TEST(BvhWrite, WriteThenParseKeepsOddLayoutsAndArbitraryDoubles) {
  const std::string text =
      "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 2 Yrotation Zposition\n"
      "JOINT a\n{\nOFFSET 1 0 0\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\n"
      "JOINT b\n{\nOFFSET 0 0 1\nCHANNELS 6 Zrotation Xposition Xrotation Yposition Yrotation "
      "Zposition\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.0333\n0 0 0 0 0 0 0 0\n";
  ParseResult r = parse(text);
  ASSERT_TRUE(r.ok()) << r.error.line << ": " << r.error.message;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1e4, 1e4);
  for (double& v : r.clip.values) v = u(rng) * std::pow(10.0, static_cast<int>(rng() % 9) - 4);
  const ParseResult back = parse(write(r.clip));
  ASSERT_TRUE(back.ok()) << back.error.message;
  expect_same_clip(r.clip, back.clip, 0.0);
}

TEST(BvhWrite, InvalidClipsAreNotWritten) {
  Clip c;
  EXPECT_FALSE(validate(c).empty());
  EXPECT_TRUE(write(c).empty());
  std::string err;
  EXPECT_FALSE(write_file(c, "/nonexistent-dir/x.bvh", &err));
  EXPECT_NE(err.find("no joints"), std::string::npos);

  ParseResult r = parse(small());
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(validate(r.clip).empty());
  EXPECT_FALSE(write_file(r.clip, "/nonexistent-dir/x.bvh", &err));
  EXPECT_NE(err.find("/nonexistent-dir/x.bvh"), std::string::npos);
  Clip bad = r.clip;
  bad.values[3] = std::nan("");
  EXPECT_TRUE(write(bad).empty());
  bad = r.clip;
  bad.values.pop_back();
  EXPECT_TRUE(write(bad).empty());
  bad = r.clip;
  bad.joints[1].name = "Hips";
  EXPECT_TRUE(write(bad).empty());
}

// One joint with three rotation channels in the given order.
Clip one_joint(const std::vector<Channel>& channels) {
  Clip c;
  Joint j;
  j.name = "j";
  j.channels = channels;
  c.joints.push_back(j);
  c.frame_count = 1;
  c.values.assign(channels.size(), 0.0);
  return c;
}

const std::vector<std::vector<Channel>>& all_orders() {
  static const std::vector<std::vector<Channel>> orders = {
      {Channel::kXrotation, Channel::kYrotation, Channel::kZrotation},
      {Channel::kXrotation, Channel::kZrotation, Channel::kYrotation},
      {Channel::kYrotation, Channel::kXrotation, Channel::kZrotation},
      {Channel::kYrotation, Channel::kZrotation, Channel::kXrotation},
      {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation},
      {Channel::kZrotation, Channel::kYrotation, Channel::kXrotation},
  };
  return orders;
}

Eigen::Matrix3d axis_rotation(Channel c, double deg) {
  return Eigen::AngleAxisd(deg * kPi / 180.0, Eigen::Vector3d::Unit(channel_axis(c)))
      .toRotationMatrix();
}

TEST(BvhPose, LocalRotationIsTheIntrinsicProductInListedOrder) {
  Clip c = one_joint({Channel::kZrotation, Channel::kYrotation, Channel::kXrotation});
  c.values = {30.0, -20.0, 75.0};
  const Eigen::Matrix3d expected = axis_rotation(Channel::kZrotation, 30.0) *
                                   axis_rotation(Channel::kYrotation, -20.0) *
                                   axis_rotation(Channel::kXrotation, 75.0);
  EXPECT_LT(angle_between(local_rotation(c, 0, 0), Eigen::Quaterniond(expected)), 1e-12);
  EXPECT_TRUE(local_rotation(c, 1, 0).isApprox(Eigen::Quaterniond::Identity()));
  EXPECT_TRUE(local_rotation(c, 0, 5).isApprox(Eigen::Quaterniond::Identity()));
}

TEST(BvhPose, EulerRoundTripForAllSixOrdersOverRandomAnglesAndNearGimbalLock) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> wide(-540.0, 540.0);
  std::uniform_real_distribution<double> sign(-1.0, 1.0);
  for (const auto& order : all_orders()) {
    SCOPED_TRACE(std::string(channel_name(order[0])) + " " + std::string(channel_name(order[1])) +
                 " " + std::string(channel_name(order[2])));
    std::vector<Eigen::Vector3d> angles;
    for (int i = 0; i < 5000; ++i) angles.emplace_back(wide(rng), wide(rng), wide(rng));
    for (int k = 0; k <= 14; ++k) {
      for (double base : {90.0, -90.0, 270.0}) {
        const double b = base + (k == 14 ? 0.0 : (sign(rng) > 0 ? 1 : -1) * std::pow(10.0, -k));
        angles.emplace_back(wide(rng), b, wide(rng));
      }
    }
    Clip c = one_joint(order);
    double worst = 0.0;
    for (const Eigen::Vector3d& a : angles) {
      c.values = {a[0], a[1], a[2]};
      const Eigen::Quaterniond q = local_rotation(c, 0, 0);
      // From unrelated current values (zeros) the rotation must still be reproduced.
      c.values = {0.0, 0.0, 0.0};
      set_local_rotation(c, 0, 0, q);
      worst = std::max(worst, angle_between(q, local_rotation(c, 0, 0)));
      // And from random current values.
      c.values = {wide(rng), wide(rng), wide(rng)};
      set_local_rotation(c, 0, 0, q);
      worst = std::max(worst, angle_between(q, local_rotation(c, 0, 0)));
    }
    EXPECT_LT(worst, 1e-9);
  }
}

TEST(BvhPose, AnUnchangedRotationWritesBackTheSameAnglesAwayFromGimbalLock) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> wide(-720.0, 720.0);
  for (const auto& order : all_orders()) {
    Clip c = one_joint(order);
    double worst = 0.0;
    int tested = 0;
    while (tested < 5000) {
      const Eigen::Vector3d a(wide(rng), wide(rng), wide(rng));
      if (std::abs(std::cos(a[1] * kPi / 180.0)) < 1e-2) continue;
      ++tested;
      c.values = {a[0], a[1], a[2]};
      set_local_rotation(c, 0, 0, local_rotation(c, 0, 0));
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(c.values[k] - a[k]));
    }
    EXPECT_LT(worst, 1e-9) << channel_name(order[0]) << channel_name(order[1])
                           << channel_name(order[2]);
  }
}

TEST(BvhPose, EditedRotationsStayUnwrappedNearTheCurrentValues) {
  Clip c = one_joint({Channel::kZrotation, Channel::kYrotation, Channel::kXrotation});
  // Current values beyond +-180; the target is 2 degrees further about the first axis.
  c.values = {350.0, 10.0, -200.0};
  const Eigen::Quaterniond q = local_rotation(c, 0, 0);
  const Eigen::Quaterniond target =
      Eigen::Quaterniond(Eigen::AngleAxisd(2.0 * kPi / 180.0, Eigen::Vector3d::UnitZ())) * q;
  set_local_rotation(c, 0, 0, target);
  EXPECT_NEAR(c.values[0], 352.0, 1e-9);
  EXPECT_NEAR(c.values[1], 10.0, 1e-9);
  EXPECT_NEAR(c.values[2], -200.0, 1e-9);
  // The second Euler solution is kept when that is what the frame holds.
  c.values = {30.0 + 180.0, 180.0 - 40.0, 50.0 + 180.0};
  set_local_rotation(c, 0, 0, local_rotation(c, 0, 0));
  EXPECT_NEAR(c.values[0], 210.0, 1e-9);
  EXPECT_NEAR(c.values[1], 140.0, 1e-9);
  EXPECT_NEAR(c.values[2], 230.0, 1e-9);
}

// Largest difference between two clips' values; *where gets its index.
double worst_difference(const Clip& a, const Clip& b, size_t* where) {
  double worst = 0.0;
  for (size_t i = 0; i < a.values.size() && i < b.values.size(); ++i) {
    const double d = std::abs(a.values[i] - b.values[i]);
    if (d > worst) {
      worst = d;
      *where = i;
    }
  }
  return worst;
}

void rewrite_every_rotation(Clip* c) {
  for (int f = 0; f < c->frame_count; ++f) {
    for (int j = 0; j < static_cast<int>(c->joints.size()); ++j) {
      set_local_rotation(*c, f, j, local_rotation(*c, f, j));
    }
  }
}

TEST(BvhPose, SetLocalRotationOfLocalRotationLeavesEveryRealClipValueUnchanged) {
  double max_abs_rotation_deg = 0.0;
  for (const ShippedClip& s : kShipped) {
    SCOPED_TRACE(s.file);
    const ParseResult r = read_file(cmu_path(s.file));
    ASSERT_TRUE(r.ok());
    for (int f = 0; f < r.clip.frame_count; ++f) {
      for (int k = 3; k < 96; ++k) {
        max_abs_rotation_deg = std::max(max_abs_rotation_deg, std::abs(r.clip.frame(f)[k]));
      }
    }
    Clip c = r.clip;
    rewrite_every_rotation(&c);
    size_t at = 0;
    const double worst = worst_difference(c, r.clip, &at);
    EXPECT_LT(worst, 1e-6) << "frame " << at / 96 << ", column " << at % 96;
  }
  // Note: the shipped clips stay within +-146 degrees (measured 145.6 in 02_05); angles beyond
  // +-180 are covered by the unwrapped variant below.
  RecordProperty("max_abs_rotation_deg", std::to_string(max_abs_rotation_deg));
  EXPECT_GT(max_abs_rotation_deg, 90.0);
}

TEST(BvhPose, SetLocalRotationOfLocalRotationKeepsRealAnglesUnwrappedBeyond180) {
  const ParseResult r = read_file(cmu_path("02_05.bvh"));
  ASSERT_TRUE(r.ok());
  Clip unwrapped = r.clip;
  // Shift every rotation column by its own multiple of 360 (-720 .. +720 degrees): the same
  // rotations, written as an unwrapping exporter would.
  for (int f = 0; f < unwrapped.frame_count; ++f) {
    for (int k = 3; k < 96; ++k) unwrapped.frame(f)[k] += 360.0 * ((k % 5) - 2);
  }
  Clip c = unwrapped;
  rewrite_every_rotation(&c);
  size_t at = 0;
  const double worst = worst_difference(c, unwrapped, &at);
  EXPECT_LT(worst, 1e-6) << "frame " << at / 96 << ", column " << at % 96;
}

TEST(BvhPose, OneAndTwoChannelJointsGetTheExactAnglesWhenRepresentable) {
  Clip one = one_joint({Channel::kXposition, Channel::kYrotation});
  one.values = {5.0, 0.0};
  set_local_rotation(one, 0, 0,
                     Eigen::Quaterniond(Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitY())));
  EXPECT_NEAR(one.values[1], -0.7 * 180.0 / kPi, 1e-9);
  EXPECT_EQ(one.values[0], 5.0);

  Clip two = one_joint({Channel::kZrotation, Channel::kXrotation});
  two.values = {400.0, 0.0};  // unwrapped current value
  const Eigen::Quaterniond q(axis_rotation(Channel::kZrotation, 45.0) *
                             axis_rotation(Channel::kXrotation, -120.0));
  set_local_rotation(two, 0, 0, q);
  EXPECT_NEAR(two.values[0], 405.0, 1e-9);
  EXPECT_NEAR(two.values[1], -120.0, 1e-9);
  EXPECT_LT(angle_between(q, local_rotation(two, 0, 0)), 1e-9);
}

TEST(BvhPose, RootPositionReadsAndWritesOnlyThePositionChannels) {
  ParseResult r = parse(small());
  ASSERT_TRUE(r.ok());
  Clip& c = r.clip;
  EXPECT_EQ(root_position(c, 0), Eigen::Vector3d(1, 2, 3));
  set_root_position(c, 1, Eigen::Vector3d(-1, -2, -3));
  EXPECT_EQ(c.values,
            (std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9, -1, -2, -3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(root_position(c, 2), Eigen::Vector3d::Zero());
}

TEST(BvhPose, GlobalRotationsComposeParentsBeforeChildren) {
  const ParseResult r = read_file(cmu_path("02_05.bvh"));
  ASSERT_TRUE(r.ok());
  const Clip& c = r.clip;
  const int f = 700;
  const std::vector<Eigen::Quaterniond> g = global_rotations(c, f);
  ASSERT_EQ(g.size(), c.joints.size());
  for (size_t j = 0; j < c.joints.size(); ++j) {
    Eigen::Quaterniond expected = Eigen::Quaterniond::Identity();
    for (int k = static_cast<int>(j); k >= 0; k = c.joints[static_cast<size_t>(k)].parent) {
      expected = local_rotation(c, f, k) * expected;
    }
    EXPECT_LT(angle_between(g[j], expected), 1e-12) << c.joints[j].name;
  }
  EXPECT_LT(angle_between(g[0], local_rotation(c, f, 0)), 1e-15);
}

// Found by fuzz_bvh (tests/fuzz/corpus/bvh/regress_no_channels_huge_frames.bvh): a clip without
// channels claimed 722 million frames in 121 bytes, and writing it back took minutes.
TEST(BvhParse, AClipWithoutChannelsCannotClaimMoreFramesThanItsLines) {
  const std::string head = "HIERARCHY\nROOT Root\n{\n  OFFSET 0 0 0\n}\nMOTION\n";
  const ParseResult huge = parse(head + "Frames: 722237611\nFrame Time: 0\n");
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.error.message.find("without channels"), std::string::npos) << huge.error.message;
  const ParseResult three = parse(head + "Frames: 3\nFrame Time: 0.1\n\n\n\n");
  ASSERT_TRUE(three.ok()) << three.error.message;
  EXPECT_EQ(three.clip.frame_count, 3);
}

}  // namespace
}  // namespace suitkf::bvh
