// Writes the generated seed corpus of the host-side parser targets into OUT_DIR/<target>/ (the
// build tree), from the writers: bvh::write, the suit-recording layout of data/suit/README.md,
// log::encode_file_header and encode_record, io::write_joint_file, sim::format_sensor_model.
// The committed text seeds of tests/fuzz/corpus/ come on top (run_fuzzer.sh). Usage:
// fuzz_host_seed_corpora OUT_DIR. Exit 0 on success, 1 if a file cannot be written or a writer
// refuses a seed.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "seed_writer.hpp"
#include "suitkf/bvh/bvh.hpp"
#include "suitkf/estimator/topologies/cmu31.hpp"
#include "suitkf/estimator/topologies/cmu31_joints.hpp"
#include "suitkf/io/joint_file.hpp"
#include "suitkf/log/log_format.hpp"
#include "suitkf/sim/sensor_model.hpp"

namespace {

namespace fs = std::filesystem;
using namespace suitkf;
using Bytes = std::vector<uint8_t>;

using fuzz::Corpus;
using fuzz::fail;
using fuzz::g_ok;

std::string crlf(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\n') out += '\r';
    out += c;
  }
  return out;
}

void append(Bytes* out, const Bytes& b) { out->insert(out->end(), b.begin(), b.end()); }

// ---- BVH

bvh::Clip two_joint_clip() {
  bvh::Clip c;
  bvh::Joint root;
  root.name = "Hips";
  root.offset = {0, 0.5, -1.25};
  root.channels = {bvh::Channel::kXposition, bvh::Channel::kYposition, bvh::Channel::kZposition,
                   bvh::Channel::kZrotation, bvh::Channel::kXrotation, bvh::Channel::kYrotation};
  bvh::Joint knee;
  knee.name = "LeftKnee";
  knee.parent = 0;
  knee.offset = {0.1, -4.5e-3, 1e10};
  knee.channels = {bvh::Channel::kXrotation};
  knee.first_channel = 6;
  knee.end_sites = {{0, -3, 0}, {1, 2, 3}};
  c.joints = {root, knee};
  c.frame_count = 3;
  c.frame_time_s = 1.0 / 120;
  c.values = {0,   1,      2,   3,     4,  5,  6,  -0.0, 1e-300, 12.5, -179.999,
              360, 7.25e5, 0.1, 1e300, -1, -2, -3, -4,   -5,     -6};
  return c;
}

void bvh_corpus(const fs::path& root) {
  Corpus bvh(root, "bvh");
  const bvh::Clip c = two_joint_clip();
  const std::string text = bvh::write(c);
  if (text.empty()) fail("bvh::write refused a seed");
  bvh.add(text);
  bvh.add(crlf(text));
  // A channel-less root with a three-deep chain and no frames.
  bvh::Clip d;
  d.joints.resize(3);
  d.joints[0].name = "Root";
  d.joints[1].name = "A";
  d.joints[1].parent = 0;
  d.joints[1].channels = {bvh::Channel::kYrotation, bvh::Channel::kZposition};
  d.joints[2].name = "B";
  d.joints[2].parent = 1;
  d.joints[2].first_channel = 2;
  d.joints[2].end_sites = {{0, 1, 0}};
  const std::string zero = bvh::write(d);
  if (zero.empty()) fail("bvh::write refused a seed");
  bvh.add(zero);
}

// ---- suit recording (data/suit/README.md)

void suit_recording_corpus(const fs::path& root) {
  Corpus csv(root, "suit_recording");
  const char* fields[] = {"qw",    "qx",    "qy",    "qz",    "gyr_x",
                          "gyr_y", "gyr_z", "acc_x", "acc_y", "acc_z"};
  std::string text = "t";
  for (const char* seg : {"hip", "foot_left"}) {
    for (const char* f : fields) text += std::string(",") + seg + "." + f;
  }
  text += "\n";
  for (int row = 0; row < 3; ++row) {
    text += std::to_string(row * 0.01);
    for (int k = 0; k < 20; ++k) text += "," + std::to_string(0.125 * (k - 7) + row);
    text += "\n";
  }
  csv.add(text);
  csv.add(crlf(text + "\n  \n"));
  // One segment, in a shuffled column order: without rows, and with one.
  std::string one = "t";
  for (int k : {3, 0, 9, 1, 8, 2, 7, 4, 6, 5}) one += std::string(",head.") + fields[k];
  one += "\n";
  csv.add(one);
  csv.add(one + "0.5,1,0,0,0,-0.25,0.5,1e-3,9.81,0,-1.5\n");
}

// ---- log

Bytes record(log::RecordType type, uint8_t source, uint64_t t, const std::string& payload) {
  log::Record r;
  r.type = type;
  r.source = source;
  r.host_time_us = t;
  r.payload.assign(payload.begin(), payload.end());
  return log::encode_record(r);
}

void log_corpus(const fs::path& root) {
  Corpus lg(root, "log");
  const Bytes header = log::encode_file_header(1700000000000000ull);
  const Bytes a = record(log::RecordType::kHostEvent, 0, 1700000000000100ull, "connected tcp:x");
  const Bytes b = record(log::RecordType::kLinkFrame, 1, 1700000000000200ull,
                         std::string("\x03\x01\x02\x05\xAA\xBB\xCC\xDD", 8));
  const Bytes c = record(log::RecordType::kLinkFrame, 2, 1700000000000300ull, "");
  Bytes clean = header;
  append(&clean, a);
  append(&clean, b);
  append(&clean, c);
  lg.add(header);
  lg.add(clean);
  // Garbage between records, a corrupt record (one flipped payload byte) and a torn tail.
  Bytes damaged = header;
  append(&damaged, {0x53, 0x4B, 0x46, 0x00, 0x42});
  append(&damaged, a);
  Bytes flipped = b;
  flipped[log::kRecordHeaderSize] ^= 0x10;
  append(&damaged, flipped);
  append(&damaged, c);
  append(&damaged, Bytes(a.begin(), a.begin() + 21));
  lg.add(damaged);
}

// ---- joint file and sensor model

void text_corpora(const fs::path& root) {
  Corpus joints(root, "joint_file");
  std::vector<std::string> names;
  for (const Segment& s : topologies::kCmu31) names.emplace_back(s.name);
  joints.add(io::write_joint_file(names, topologies::kCmu31Joints));
  joints.add(std::string("LeftLeg dof=1 axis=0.9397,0.3420,0 range=-10,135 rate=12.5\r\n") +
             "Head dof=0 # fixed\n" +
             "LeftFoot dof=2 axis2=0,1,0 range2=-15,25 axis1=1,0,0 range1=-54,50\n");

  Corpus model(root, "sensor_model");
  sim::SensorModelParams p;
  model.add(sim::format_sensor_model(p));
  p.mounting_deg = 5;
  p.noise_deg = 1.5;
  p.spike_rate_hz = 0.2;
  p.twist_rate_hz = 0.05;
  p.dropout_rate_hz = 0.5;
  p.latency_s = 0.012;
  p.quantization_bits = 0;
  p.gyro = true;
  model.add("# noisy suit\n" + sim::format_sensor_model(p) + "\nnoise-deg = 2 # again\n");
}

}  // namespace

int main(int argc, char** argv) {
  suitkf::fuzz::g_program = "fuzz_host_seed_corpora";
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_host_seed_corpora OUT_DIR\n");
    return 2;
  }
  const fs::path root = argv[1];
  bvh_corpus(root);
  suit_recording_corpus(root);
  log_corpus(root);
  text_corpora(root);
  return g_ok ? 0 : 1;
}
