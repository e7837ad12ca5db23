#include "suitkf/log/log_reader.hpp"

#include <cstring>
#include <fstream>
#include <iterator>

#include "little_endian.hpp"
#include "suitkf/protocol/crc.hpp"

namespace suitkf::log {
namespace {

// Offset of the next sync word at or after `from`, or `size` if there is none.
size_t find_sync(const uint8_t* b, size_t size, size_t from) {
  for (size_t i = from; i + 4 <= size; ++i) {
    if (load_le(b + i, 4) == kRecordSync) return i;
  }
  return size;
}

enum class Parse { kRecord, kCorrupt, kTorn };

Parse parse_record_at(const uint8_t* b, size_t size, size_t at, Record* out, size_t* length) {
  if (size - at < kRecordHeaderSize) return Parse::kTorn;
  const size_t n = load_le(b + at + 4, 2);
  if (n > kMaxPayloadSize) return Parse::kCorrupt;
  const size_t total = kRecordHeaderSize + n + kRecordTrailerSize;
  if (size - at < total) return Parse::kTorn;
  const uint32_t crc = protocol::crc32c(protocol::ConstByteSpan(b + at + 4, 12 + n));
  if (crc != load_le(b + at + kRecordHeaderSize + n, 4)) return Parse::kCorrupt;
  const uint8_t type = b[at + 6];
  if (type != static_cast<uint8_t>(RecordType::kLinkFrame) &&
      type != static_cast<uint8_t>(RecordType::kHostEvent)) {
    return Parse::kCorrupt;  // a valid CRC on an unknown type: a newer writer; skip it
  }
  out->type = static_cast<RecordType>(type);
  out->source = b[at + 7];
  out->host_time_us = load_le(b + at + 8, 8);
  out->payload.assign(b + at + kRecordHeaderSize, b + at + kRecordHeaderSize + n);
  *length = total;
  return Parse::kRecord;
}

}  // namespace

ReadResult parse_log(const uint8_t* bytes, size_t size) {
  ReadResult result;
  if (size < kFileHeaderSize || std::memcmp(bytes, kFileMagic, sizeof(kFileMagic)) != 0) {
    result.error = "not a suitkf log (no SUITKFLG header)";
    return result;
  }
  if (protocol::crc32c(protocol::ConstByteSpan(bytes, 28)) != load_le(bytes + 28, 4)) {
    result.error = "suitkf log header is corrupt (bad CRC)";
    return result;
  }
  const uint64_t version = load_le(bytes + 8, 2);
  const size_t header_size = load_le(bytes + 10, 2);
  if (version != kFormatVersion || header_size < kFileHeaderSize || header_size > size) {
    result.error = "unsupported suitkf log version " + std::to_string(version);
    return result;
  }
  result.report.created_unix_us = load_le(bytes + 16, 8);
  size_t at = header_size;
  while (at < size) {
    const size_t sync = find_sync(bytes, size, at);
    if (sync == size) {
      // Nothing more starts a record. A tail shorter than a sync word may be a torn write.
      (size - at < 4 ? result.report.torn_tail_bytes : result.report.skipped_bytes) += size - at;
      break;
    }
    result.report.skipped_bytes += sync - at;
    Record record;
    size_t length = 0;
    switch (parse_record_at(bytes, size, sync, &record, &length)) {
      case Parse::kRecord:
        result.records.push_back(std::move(record));
        at = sync + length;
        break;
      case Parse::kCorrupt:
        ++result.report.corrupt_records;
        at = sync + 1;  // a record may start inside the corrupt one
        break;
      case Parse::kTorn: {
        // Either the writer died mid-record, or corruption made a length overrun the file: look
        // for a later record before calling it a torn tail.
        const size_t next = find_sync(bytes, size, sync + 1);
        if (next == size) {
          result.report.torn_tail_bytes += size - sync;
          at = size;
        } else {
          ++result.report.corrupt_records;
          at = sync + 1;
        }
        break;
      }
    }
  }
  result.report.records = result.records.size();
  return result;
}

ReadResult read_log(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ReadResult r;
    r.error = "cannot open " + path;
    return r;
  }
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  ReadResult r = parse_log(bytes.data(), bytes.size());
  if (!r.ok()) r.error = path + ": " + r.error;
  return r;
}

}  // namespace suitkf::log
