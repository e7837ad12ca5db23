// The crash-safe log: what a killed or corrupted log still gives back.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "suitkf/log/log_reader.hpp"
#include "suitkf/log/log_writer.hpp"
#include "suitkf/log/pose_stream.hpp"

namespace suitkf::log {
namespace {

std::string temp_path(const char* name) {
  return ::testing::TempDir() + "/" + name + "_" + std::to_string(::getpid()) + ".skflog";
}

std::vector<uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Record i carries i in its time and a payload of i % 50 + 1 bytes of value i.
Record numbered_record(uint32_t i) {
  Record r;
  r.type = RecordType::kLinkFrame;
  r.source = static_cast<uint8_t>(i % 3);
  r.host_time_us = 1000000ull + i;
  r.payload.assign(i % 50 + 1, static_cast<uint8_t>(i));
  return r;
}

std::vector<uint8_t> log_with_records(uint32_t n, std::vector<size_t>* record_ends) {
  std::vector<uint8_t> bytes = encode_file_header(42);
  for (uint32_t i = 0; i < n; ++i) {
    const std::vector<uint8_t> r = encode_record(numbered_record(i));
    bytes.insert(bytes.end(), r.begin(), r.end());
    if (record_ends != nullptr) record_ends->push_back(bytes.size());
  }
  return bytes;
}

void expect_numbered(const std::vector<Record>& records, uint32_t first, uint32_t count) {
  ASSERT_EQ(records.size(), count);
  for (uint32_t k = 0; k < count; ++k) {
    const Record want = numbered_record(first + k);
    EXPECT_EQ(records[k].host_time_us, want.host_time_us);
    EXPECT_EQ(records[k].source, want.source);
    EXPECT_EQ(records[k].payload, want.payload);
  }
}

TEST(LogFile, WriterOutputReadsBackRecordForRecord) {
  const std::string path = temp_path("roundtrip");
  std::remove(path.c_str());
  std::string error;
  LogWriter w;
  ASSERT_TRUE(w.open(path, WriterOptions{}, &error)) << error;
  for (uint32_t i = 0; i < 200; ++i) ASSERT_TRUE(w.append(numbered_record(i), &error)) << error;
  ASSERT_TRUE(w.close(&error)) << error;
  // Reopening appends after what is there.
  ASSERT_TRUE(w.open(path, WriterOptions{}, &error)) << error;
  for (uint32_t i = 200; i < 250; ++i) ASSERT_TRUE(w.append(numbered_record(i), &error));
  ASSERT_TRUE(w.close(&error));

  const ReadResult r = read_log(path);
  ASSERT_TRUE(r.ok()) << r.error;
  expect_numbered(r.records, 0, 250);
  EXPECT_EQ(r.report.corrupt_records, 0u);
  EXPECT_EQ(r.report.skipped_bytes, 0u);
  EXPECT_EQ(r.report.torn_tail_bytes, 0u);
  std::remove(path.c_str());
}

TEST(LogFile, EveryCompleteRecordSurvivesATruncationAtAnyByte) {
  std::vector<size_t> ends;
  const std::vector<uint8_t> bytes = log_with_records(40, &ends);
  for (size_t cut = kFileHeaderSize; cut <= bytes.size(); ++cut) {
    const ReadResult r = parse_log(bytes.data(), cut);
    ASSERT_TRUE(r.ok()) << "cut at " << cut << ": " << r.error;
    uint32_t complete = 0;
    while (complete < ends.size() && ends[complete] <= cut) ++complete;
    expect_numbered(r.records, 0, complete);
    const size_t tail = cut - (complete == 0 ? kFileHeaderSize : ends[complete - 1]);
    EXPECT_EQ(r.report.torn_tail_bytes, tail) << "cut at " << cut;
    EXPECT_EQ(r.report.corrupt_records, 0u);
  }
}

TEST(LogFile, ACorruptByteCostsOnlyItsOwnRecord) {
  std::vector<size_t> ends;
  const std::vector<uint8_t> clean = log_with_records(30, &ends);
  for (uint32_t victim = 0; victim < 30; ++victim) {
    const size_t begin = victim == 0 ? kFileHeaderSize : ends[victim - 1];
    for (size_t at = begin; at < ends[victim]; at += 7) {
      std::vector<uint8_t> bytes = clean;
      bytes[at] ^= 0x5A;
      const ReadResult r = parse_log(bytes.data(), bytes.size());
      ASSERT_TRUE(r.ok());
      ASSERT_EQ(r.records.size(), 29u) << "record " << victim << " byte " << at;
      EXPECT_GE(r.report.corrupt_records + (r.report.skipped_bytes > 0 ? 1 : 0), 1u);
      for (size_t k = 0; k < r.records.size(); ++k) {
        const uint32_t expect = static_cast<uint32_t>(k < victim ? k : k + 1);
        EXPECT_EQ(r.records[k].host_time_us, numbered_record(expect).host_time_us);
      }
    }
  }
}

TEST(LogFile, GarbageBetweenRecordsIsSkippedAndCounted) {
  std::vector<uint8_t> bytes = encode_file_header(7);
  for (uint32_t i = 0; i < 10; ++i) {
    const std::vector<uint8_t> r = encode_record(numbered_record(i));
    bytes.insert(bytes.end(), r.begin(), r.end());
    // Garbage that even contains a sync word followed by nonsense.
    const uint8_t junk[] = {0x53, 0x4B, 0x46, 0x52, 0xFF, 0xFF, 1, 2, 3};
    bytes.insert(bytes.end(), junk, junk + sizeof(junk));
  }
  const ReadResult r = parse_log(bytes.data(), bytes.size());
  ASSERT_TRUE(r.ok());
  expect_numbered(r.records, 0, 10);
  // Each fake sync word with a record after it is a rejected record; the last one, with nothing
  // after it, is indistinguishable from a record torn by a crash.
  EXPECT_EQ(r.report.corrupt_records, 9u);
  EXPECT_EQ(r.report.torn_tail_bytes, 9u);
  EXPECT_GT(r.report.skipped_bytes, 0u);
}

TEST(LogFile, RefusesToAppendToAFileThatIsNotALog) {
  const std::string path = temp_path("notalog");
  { std::ofstream(path) << "precious notes\n"; }
  LogWriter w;
  std::string error;
  EXPECT_FALSE(w.open(path, WriterOptions{}, &error));
  EXPECT_NE(error.find("not a suitkf log"), std::string::npos) << error;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "precious notes");
  std::remove(path.c_str());
  EXPECT_FALSE(parse_log(reinterpret_cast<const uint8_t*>("precious"), 8).ok());
}

// A logger killed with SIGKILL mid-stream: every record whose append() had returned is in the file.
TEST(LogFile, KillNineLosesNoAcknowledgedRecord) {
  const std::string path = temp_path("kill9");
  std::remove(path.c_str());
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(pipe_fds[0]);
    LogWriter w;
    std::string error;
    if (!w.open(path, WriterOptions{}, &error)) ::_exit(3);
    for (uint32_t i = 0;; ++i) {
      if (!w.append(numbered_record(i), &error)) ::_exit(4);
      const uint32_t done = i + 1;  // acknowledged to the parent only after append() returned
      if (::write(pipe_fds[1], &done, sizeof(done)) != sizeof(done)) ::_exit(5);
    }
  }
  ::close(pipe_fds[1]);
  uint32_t acknowledged = 0;
  while (acknowledged < 3000) {
    ASSERT_EQ(::read(pipe_fds[0], &acknowledged, sizeof(acknowledged)),
              static_cast<ssize_t>(sizeof(acknowledged)));
  }
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  uint32_t more = 0;  // acknowledgements still in the pipe
  while (::read(pipe_fds[0], &more, sizeof(more)) == static_cast<ssize_t>(sizeof(more))) {
    acknowledged = more;
  }
  ::close(pipe_fds[0]);

  const ReadResult r = read_log(path);
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_GE(r.records.size(), acknowledged);
  expect_numbered(r.records, 0, static_cast<uint32_t>(r.records.size()));
  EXPECT_EQ(r.report.corrupt_records, 0u);
  std::remove(path.c_str());
}

Record pose_record(uint32_t sequence) {
  protocol::PoseFrame p;
  p.sequence = sequence;
  p.timestamp_us = sequence * 4167ull;
  p.segment_count = 23;
  uint8_t wire[protocol::kMaxWireFrameSize];
  const protocol::EncodeResult e = protocol::encode_payload(p, protocol::ByteSpan(wire));
  Record r;
  r.host_time_us = sequence;
  r.payload.assign(wire, wire + e.size - 1);  // without the 0x00 delimiter, as the logger keeps it
  return r;
}

TEST(PoseStream, SequenceNumbersShowWhatTheHostMissed) {
  std::vector<Record> records;
  for (uint32_t s : {0xFFFFFFFEu, 0xFFFFFFFFu, 0u, 1u, 4u, 5u, 5u, 6u, 2u, 3u}) {
    records.push_back(pose_record(s));
  }
  Record other = pose_record(100);
  other.source = 1;  // another suit in the same file
  records.push_back(other);
  Record broken = pose_record(7);
  broken.payload[3] ^= 0xFF;
  records.push_back(broken);

  const PoseStream s = decode_pose_stream(records, 0);
  ASSERT_EQ(s.gaps.size(), 1u);
  EXPECT_EQ(s.gaps[0].first, 2u);
  EXPECT_EQ(s.gaps[0].count, 2u);
  EXPECT_EQ(s.missed_frames, 2u);
  EXPECT_EQ(s.duplicate_frames, 1u);
  EXPECT_EQ(s.restarts, 1u);  // 6 -> 2: backwards
  EXPECT_EQ(s.undecodable, 1u);
  EXPECT_EQ(s.poses.size(), 9u);
  EXPECT_EQ(decode_pose_stream(records, 1).poses.size(), 1u);
}

}  // namespace
}  // namespace suitkf::log
