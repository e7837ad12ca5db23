// libFuzzer target: the log reader, log::parse_log (host-tools/include/suitkf/log/log_reader.hpp).
//
// Input: the bytes of a log file, each parse given a heap block of exactly the size it is told
// (AddressSanitizer sees any read outside it).
// Properties:
// - the file is accepted exactly when it has the documented header (magic, header CRC, version 1,
//   a header size from 32 to the file size), and then reports the header's creation time;
// - every recovered record re-encodes (encode_record) to bytes of the input, the records in file
//   order, not overlapping, after the header; report.records counts them;
// - the report accounts for every byte after the header: records, skipped and torn bytes, and the
//   one sync byte at which each corrupt record is given up (the scan resumes right after it);
// - crash safety: cut at any byte, the log still gives every record that ended before the cut,
//   in order, ahead of whatever else the cut makes readable;
// - resynchronisation: a valid record appended after any garbage is recovered, unless a
//   CRC-valid record that starts in the garbage runs into it (as the reader must then believe).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz_check.hpp"
#include "suitkf/log/log_format.hpp"
#include "suitkf/log/log_reader.hpp"
#include "suitkf/protocol/crc.hpp"

namespace {

using namespace suitkf::log;
using Bytes = std::vector<uint8_t>;

uint64_t le(const uint8_t* p, size_t n) {
  uint64_t v = 0;
  for (size_t i = 0; i < n; ++i) v |= static_cast<uint64_t>(p[i]) << (8 * i);
  return v;
}

bool header_valid(const Bytes& b) {
  if (b.size() < kFileHeaderSize || std::memcmp(b.data(), kFileMagic, 8) != 0) return false;
  if (suitkf::protocol::crc32c(suitkf::protocol::ConstByteSpan(b.data(), 28)) != le(&b[28], 4)) {
    return false;
  }
  const size_t header_size = le(&b[10], 2);
  return le(&b[8], 2) == kFormatVersion && header_size >= kFileHeaderSize &&
         header_size <= b.size();
}

// parse_log over an exact-size copy of the first n bytes.
ReadResult parse_prefix(const Bytes& b, size_t n) {
  const Bytes copy(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(n));
  return parse_log(copy.data(), copy.size());
}

struct Span {
  size_t begin, end;
};

// Where each record's encoding lies in b: the records in order, not overlapping, after the
// header, each placed as late as that allows (so never earlier than where the reader found it,
// should the same bytes occur twice). Checks that such a placement exists.
std::vector<Span> locate(const Bytes& b, const ReadResult& r) {
  std::vector<Span> spans(r.records.size());
  const auto first = b.begin() + static_cast<std::ptrdiff_t>(le(&b[10], 2));
  auto limit = b.end();
  for (size_t k = r.records.size(); k-- > 0;) {
    const Record& rec = r.records[k];
    FUZZ_CHECK(rec.payload.size() <= kMaxPayloadSize);
    FUZZ_CHECK(rec.type == RecordType::kLinkFrame || rec.type == RecordType::kHostEvent);
    const Bytes enc = encode_record(rec);
    const auto it = std::find_end(first, limit, enc.begin(), enc.end());
    FUZZ_CHECK(it != limit || enc.empty());
    const size_t at = static_cast<size_t>(it - b.begin());
    spans[k] = {at, at + enc.size()};
    limit = it;
  }
  return spans;
}

// A CRC-valid record of a known type starting before `boundary` and ending after it, in b.
bool valid_record_across(const Bytes& b, size_t from, size_t boundary) {
  for (size_t p = from; p < boundary && p + kRecordHeaderSize <= b.size(); ++p) {
    if (le(&b[p], 4) != kRecordSync) continue;
    const size_t n = le(&b[p + 4], 2);
    const size_t end = p + kRecordHeaderSize + n + kRecordTrailerSize;
    if (n > kMaxPayloadSize || end <= boundary || end > b.size()) continue;
    if (b[p + 6] != 1 && b[p + 6] != 2) continue;
    const uint32_t crc =
        suitkf::protocol::crc32c(suitkf::protocol::ConstByteSpan(&b[p + 4], 12 + n));
    if (crc == le(&b[end - 4], 4)) return true;
  }
  return false;
}

bool same_record(const Record& a, const Record& b) {
  return a.type == b.type && a.source == b.source && a.host_time_us == b.host_time_us &&
         a.payload == b.payload;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const Bytes in(data, data + size);
  const ReadResult r = parse_prefix(in, in.size());
  FUZZ_CHECK(r.ok() == header_valid(in));
  if (!r.ok()) {
    FUZZ_CHECK(r.records.empty());
    return 0;
  }
  const size_t header_size = le(&in[10], 2);
  FUZZ_CHECK(r.report.created_unix_us == le(&in[16], 8));
  FUZZ_CHECK(r.report.records == r.records.size());
  const std::vector<Span> spans = locate(in, r);
  size_t record_bytes = 0;
  for (const Record& rec : r.records) {
    record_bytes += kRecordHeaderSize + rec.payload.size() + kRecordTrailerSize;
  }
  FUZZ_CHECK(record_bytes + r.report.skipped_bytes + r.report.torn_tail_bytes +
                 r.report.corrupt_records ==
             in.size() - header_size);

  // Crash safety: cut somewhere after the header (the last byte picks where).
  const size_t cut =
      header_size + (size > 0 ? data[size - 1] * 131u : 0u) % (in.size() - header_size + 1);
  const ReadResult c = parse_prefix(in, cut);
  FUZZ_CHECK(c.ok());
  size_t kept = 0;
  while (kept < spans.size() && spans[kept].end <= cut) ++kept;
  FUZZ_CHECK(c.records.size() >= kept);
  for (size_t k = 0; k < kept; ++k) FUZZ_CHECK(same_record(c.records[k], r.records[k]));

  // Resynchronisation: append one record (a sync word in its payload, for good measure).
  Record known;
  known.type = RecordType::kHostEvent;
  known.source = 7;
  known.host_time_us = 0x0102030405060708ull;
  known.payload = {'S', 'K', 'F', 'R', 'o', 'k'};
  const Bytes tail = encode_record(known);
  Bytes more = in;
  more.insert(more.end(), tail.begin(), tail.end());
  const ReadResult m = parse_prefix(more, more.size());
  FUZZ_CHECK(m.ok());
  locate(more, m);
  const bool found = !m.records.empty() && same_record(m.records.back(), known);
  FUZZ_CHECK(found || valid_record_across(more, header_size, in.size()));
  return 0;
}
