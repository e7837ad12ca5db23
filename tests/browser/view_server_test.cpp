// The pieces behind `suitkf view`, without a browser: HTTP parsing, the routes of the page and
// its API (nothing outside the page's files is served), constraint violations, a log as a track,
// the live feed, and the server over a real loopback socket.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

#include "suitkf/log/log_writer.hpp"
#include "suitkf/view/http_server.hpp"
#include "suitkf/view/joint_ranges.hpp"
#include "suitkf/view/live_feed.hpp"
#include "suitkf/view/log_track.hpp"
#include "suitkf/view/view_app.hpp"
#include "suitkf/view/view_json.hpp"

namespace suitkf::view {
namespace {

HttpRequest get(const std::string& target) {
  HttpRequest r;
  EXPECT_EQ(parse_request("GET " + target + " HTTP/1.1\r\nHost: x\r\n\r\n", &r), ParseStatus::kOk)
      << target;
  return r;
}

const log::KnownTopology& suit23() {
  const log::KnownTopology* t = log::find_topology("suit23");
  EXPECT_NE(t, nullptr);
  return *t;
}

// A suit23 pose frame, every segment at rest except `joint`, rotated by `angle_rad` about X
// relative to its parent (so its children turn with it).
protocol::PoseFrame pose_with(uint32_t sequence, int joint, double angle_rad) {
  const log::KnownTopology& s = suit23();
  protocol::PoseFrame p;
  p.sequence = sequence;
  p.timestamp_us = 5000000 + sequence * 10000ull;
  p.segment_count = static_cast<uint8_t>(s.count);
  p.root_position_mm[1] = 950;
  std::vector<Eigen::Quaterniond> world(s.count);
  for (int i = 0; i < s.count; ++i) {
    const Eigen::Quaterniond local =
        i == joint ? Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitX()))
                   : Eigen::Quaterniond::Identity();
    const int parent = s.segments[i].parent;
    world[i] = parent < 0 ? local : world[parent] * local;
    const double c[4] = {world[i].w(), world[i].x(), world[i].y(), world[i].z()};
    for (int k = 0; k < 4; ++k) {
      p.segments[i].q_world_segment_q14[k] = protocol::to_q14(static_cast<float>(c[k]));
    }
  }
  return p;
}

int joint_index(const char* name) {
  const log::KnownTopology& s = suit23();
  for (int i = 0; i < s.count; ++i) {
    if (std::string(s.segments[i].name) == name) return i;
  }
  return -1;
}

TEST(HttpMessage, ParsesTheRequestLineAndDecodesTheQuery) {
  HttpRequest r;
  ASSERT_EQ(parse_request("GET /api/frames?track=1&from=20&name=a%20b+c HTTP/1.1\r\n"
                          "Host: 127.0.0.1\r\n\r\n",
                          &r),
            ParseStatus::kOk);
  EXPECT_EQ(r.method, "GET");
  EXPECT_EQ(r.path, "/api/frames");
  EXPECT_EQ(r.param("track"), "1");
  EXPECT_EQ(r.param("from"), "20");
  EXPECT_EQ(r.param("name"), "a b c");
  EXPECT_EQ(r.param("count", "7"), "7");
}

TEST(HttpMessage, RejectsMalformedIncompleteAndOversizedHeads) {
  HttpRequest r;
  EXPECT_EQ(parse_request("GET / HTTP/1.1\r\nHost: x\r\n", &r), ParseStatus::kIncomplete);
  EXPECT_EQ(parse_request("GARBAGE\r\n\r\n", &r), ParseStatus::kBad);
  EXPECT_EQ(parse_request("GET relative HTTP/1.1\r\n\r\n", &r), ParseStatus::kBad);
  EXPECT_EQ(parse_request("GET /a%2 HTTP/1.1\r\n\r\n", &r), ParseStatus::kBad);
  EXPECT_EQ(parse_request("GET /a%00b HTTP/1.1\r\n\r\n", &r), ParseStatus::kBad);
  EXPECT_EQ(parse_request("GET / SPDY/3\r\n\r\n", &r), ParseStatus::kBad);
  EXPECT_EQ(parse_request("GET / HTTP/1.1\r\nX: " + std::string(kMaxHeaderBytes, 'a'), &r),
            ParseStatus::kTooLarge);
}

TEST(HttpMessage, ResponseCarriesItsLengthAndHeadOmitsTheBody) {
  HttpResponse r;
  r.body = "{\"a\":1}";
  const std::string full = serialize_response(r, false);
  EXPECT_NE(full.find("HTTP/1.1 200 OK\r\n"), std::string::npos);
  EXPECT_NE(full.find("Content-Length: 7\r\n"), std::string::npos);
  EXPECT_EQ(full.substr(full.size() - 7), r.body);
  const std::string head = serialize_response(r, true);
  EXPECT_EQ(head.find(r.body), std::string::npos);
}

TEST(ViewJson, EscapesStrings) { EXPECT_EQ(json_string("a\"b\\c\nd"), "\"a\\\"b\\\\c\\u000ad\""); }

TEST(JointRanges, FlagsAKneeBentBackwardsButNotOneBentForwards) {
  Track t;
  t.skeleton = skeleton_of(suit23());
  ASSERT_EQ(t.skeleton.ranges.size(), t.skeleton.joints.size());
  const int knee = joint_index("RightLowerLeg");  // hinge about +X, -10..135 degrees
  ASSERT_GE(knee, 0);
  const double deg = M_PI / 180;
  const TrackFrame bent = frame_from_pose(pose_with(1, knee, 60 * deg), 0, t.skeleton, 0);
  EXPECT_TRUE(bent.violations.empty());
  const TrackFrame back = frame_from_pose(pose_with(1, knee, -30 * deg), 0, t.skeleton, 0);
  ASSERT_EQ(back.violations.size(), 1u);
  EXPECT_EQ(back.violations[0].joint, knee);
  EXPECT_NEAR(back.violations[0].excess_deg, 20.0, 0.1);
  // Within the 1-degree tolerance of metrics::constraint_figures: not flagged.
  const TrackFrame edge = frame_from_pose(pose_with(1, knee, -10.5 * deg), 0, t.skeleton, 0);
  EXPECT_TRUE(edge.violations.empty());
}

TEST(LogTrack, ReadsTheLoggedPosesWithTheSkeletonOfTheHello) {
  const std::string path = ::testing::TempDir() + "/view_track_" + std::to_string(::getpid());
  std::remove(path.c_str());
  log::LogWriter writer;
  std::string error;
  ASSERT_TRUE(writer.open(path, log::WriterOptions{}, &error)) << error;
  uint8_t wire[protocol::kMaxWireFrameSize];
  protocol::DeviceHello hello;
  hello.topology_hash = suit23().hash;
  hello.segment_count = static_cast<uint8_t>(suit23().count);
  hello.frame_rate_hz = 100;
  protocol::EncodeResult e = protocol::encode_payload(hello, protocol::ByteSpan(wire));
  ASSERT_TRUE(writer.append_link_frame(0, 1, wire, e.size - 1, &error)) << error;
  for (uint32_t s : {10u, 11u, 14u}) {
    e = protocol::encode_payload(pose_with(s, 3, 0.2), protocol::ByteSpan(wire));
    ASSERT_TRUE(writer.append_link_frame(0, 100 + s, wire, e.size - 1, &error)) << error;
  }
  ASSERT_TRUE(writer.close(&error)) << error;

  Track t;
  ASSERT_TRUE(track_from_log(path, LogTrackOptions{}, &t, &error)) << error;
  EXPECT_EQ(t.skeleton.name, "suit23");
  ASSERT_EQ(t.frames.size(), 3u);
  EXPECT_EQ(t.frames[2].sequence, 14u);
  EXPECT_NEAR(t.frames[2].time_s, 0.04, 1e-9);  // device clock from the first frame
  EXPECT_EQ(t.frames[2].host_time_us, 114u);
  EXPECT_NEAR(t.frames[0].root_m[1], 0.95, 1e-9);
  EXPECT_NE(t.summary.find("2 missed"), std::string::npos) << t.summary;

  LogTrackOptions other;
  other.source = 3;
  EXPECT_FALSE(track_from_log(path, other, &t, &error));
  EXPECT_NE(error.find("no pose frames"), std::string::npos) << error;
  std::remove(path.c_str());
}

TEST(ViewApp, ServesThePageTheApiAndFiguresButNothingElse) {
  const std::string web = ::testing::TempDir() + "/view_web_" + std::to_string(::getpid());
  ASSERT_EQ(::mkdir(web.c_str(), 0700) == 0 || errno == EEXIST, true);
  std::ofstream(web + "/index.html") << "<html>page</html>";
  std::ofstream(web + "/secret.txt") << "not for the browser";
  ViewContent c;
  c.web_dir = web;
  c.figures_dir = web;
  std::ofstream(web + "/fig_1.svg") << "<svg/>";
  c.tracks.emplace_back();
  c.tracks[0].label = "filtered";
  c.tracks[0].skeleton = skeleton_of(suit23());
  for (uint32_t s = 0; s < 5; ++s) {
    c.tracks[0].frames.push_back(frame_from_pose(pose_with(s, 2, 0.1), 0, c.tracks[0].skeleton, 0));
  }

  EXPECT_EQ(handle_view_request(c, get("/")).body, "<html>page</html>");
  EXPECT_EQ(handle_view_request(c, get("/secret.txt")).status, 404);
  EXPECT_EQ(handle_view_request(c, get("/../index.html")).status, 404);
  EXPECT_EQ(handle_view_request(c, get("/figures/..%2Fsecret.txt")).status, 404);
  const HttpResponse fig = handle_view_request(c, get("/figures/fig_1.svg"));
  EXPECT_EQ(fig.status, 200);
  EXPECT_EQ(fig.content_type, "image/svg+xml");
  EXPECT_NE(handle_view_request(c, get("/api/info")).body.find("\"fig_1.svg\""), std::string::npos);

  const HttpResponse range = handle_view_request(c, get("/api/frames?track=0&from=3&count=10"));
  EXPECT_EQ(range.status, 200);
  EXPECT_NE(range.body.find("{\"from\":3,\"total\":5,"), std::string::npos) << range.body;
  EXPECT_NE(range.body.find("\"i\":4,"), std::string::npos);
  EXPECT_EQ(range.body.find("\"i\":2,"), std::string::npos);
  EXPECT_EQ(handle_view_request(c, get("/api/frames?track=1")).status, 404);
  EXPECT_EQ(handle_view_request(c, get("/api/frames?track=0&from=-1")).status, 400);
  EXPECT_EQ(handle_view_request(c, get("/api/live")).status, 404);
  EXPECT_NE(missing_page_files(web).find("three.module.js"), std::string::npos);
  std::ofstream(web + "/three.missing") << "npm could not reach the registry\n";
  EXPECT_NE(missing_page_files(web).find("npm could not reach the registry"), std::string::npos);
}

TEST(LiveFeed, HandsOutTheFramesNotYetSeenNewestFirstWhenBehind) {
  LiveFeed feed;
  std::string body;
  EXPECT_FALSE(feed.skeleton_json(&body));
  Track info;
  info.skeleton = skeleton_of(suit23());
  feed.set_track_info(info);
  EXPECT_TRUE(feed.skeleton_json(&body));
  for (uint32_t s = 0; s < kLiveCapacity + 10; ++s) {
    feed.push(frame_from_pose(pose_with(s, 2, 0.1), 0, info.skeleton, 0));
  }
  const uint64_t next = kLiveCapacity + 10;
  // Far behind: only the newest `max` frames.
  body = feed.frames_json(0, 2);
  EXPECT_NE(body.find("{\"next\":" + std::to_string(next)), std::string::npos);
  EXPECT_NE(body.find("\"i\":" + std::to_string(next - 1)), std::string::npos);
  EXPECT_NE(body.find("\"i\":" + std::to_string(next - 2)), std::string::npos);
  EXPECT_EQ(body.find("\"i\":" + std::to_string(next - 3)), std::string::npos);
  // Up to date: nothing.
  EXPECT_EQ(feed.frames_json(next, 64).find("\"i\":"), std::string::npos);
}

TEST(HttpServer, AnswersOnLoopbackAndStops) {
  HttpServer server;
  std::string error;
  ASSERT_TRUE(server.listen(0, &error)) << error;
  ASSERT_NE(server.port(), 0);
  std::atomic<bool> stop{false};
  std::thread serving([&] {
    server.serve(
        [](const HttpRequest& r) {
          HttpResponse out;
          out.body = "{\"path\":" + json_string(r.path) + "}";
          return out;
        },
        stop);
  });
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(server.port());
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
  const std::string request = "GET /hello?x=1 HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  ASSERT_EQ(::send(fd, request.data(), request.size(), 0), static_cast<ssize_t>(request.size()));
  std::string reply;
  char buf[512];
  for (ssize_t n; (n = ::recv(fd, buf, sizeof(buf), 0)) > 0;) reply.append(buf, size_t(n));
  ::close(fd);
  stop = true;
  serving.join();
  EXPECT_EQ(reply.rfind("HTTP/1.1 200 OK\r\n", 0), 0u) << reply;
  EXPECT_NE(reply.find("\r\n\r\n{\"path\":\"/hello\"}"), std::string::npos) << reply;
}

}  // namespace
}  // namespace suitkf::view
