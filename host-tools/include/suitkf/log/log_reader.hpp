// Reads a suitkf log back, recovering every complete record: a record that fails its CRC or runs
// past the end of the file is skipped and counted, and the scan resumes at the next sync word.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/log/log_format.hpp"

namespace suitkf::log {

struct ReadReport {
  uint64_t created_unix_us = 0;
  size_t records = 0;
  size_t corrupt_records = 0;  // a sync word and a header, but the CRC failed or the length is bad
  size_t skipped_bytes = 0;    // bytes between records that belonged to no valid record
  size_t torn_tail_bytes = 0;  // an incomplete record at the end (the writer was killed mid-write)
};

struct ReadResult {
  std::string error;  // empty on success: the file opened and has a valid header
  std::vector<Record> records;
  ReadReport report;

  bool ok() const { return error.empty(); }
};

// Parses a whole log held in memory. Never reads outside `bytes`.
ReadResult parse_log(const uint8_t* bytes, size_t size);
ReadResult read_log(const std::string& path);

}  // namespace suitkf::log
