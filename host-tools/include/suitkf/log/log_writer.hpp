// Appends records to a suitkf log. One write() per record on an O_APPEND descriptor, so that a
// killed process leaves only whole records behind it (the kernel keeps what write() accepted);
// fdatasync() at most every `sync_interval_ms` bounds what a power cut can take. Thread-safe:
// several suits' sessions may append to one log.
#pragma once

#include <cstdint>
#include <mutex>
#include <string>

#include "suitkf/log/log_format.hpp"

namespace suitkf::log {

struct WriterOptions {
  uint32_t sync_interval_ms = 1000;  // 0: fdatasync after every record
};

class LogWriter {
 public:
  LogWriter() = default;
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;
  ~LogWriter();

  // Creates the file (with its header) or appends to an existing log. False with *error set if it
  // cannot be opened or is not a suitkf log.
  bool open(const std::string& path, const WriterOptions& options, std::string* error);
  // False with *error on a failed or short write (disk full): the caller stops logging, loudly.
  bool append(const Record& record, std::string* error);
  bool append_link_frame(uint8_t source, uint64_t host_time_us, const uint8_t* frame, size_t size,
                         std::string* error);
  bool append_event(uint8_t source, uint64_t host_time_us, const std::string& text,
                    std::string* error);
  // fdatasync now.
  bool sync(std::string* error);
  bool close(std::string* error);
  bool is_open() const { return fd_ >= 0; }
  uint64_t records_written() const { return records_; }

 private:
  bool sync_locked(std::string* error);

  std::mutex mutex_;
  int fd_ = -1;
  WriterOptions options_;
  uint64_t last_sync_ms_ = 0;
  uint64_t records_ = 0;
};

// Unix time now, microseconds.
uint64_t unix_time_us();

}  // namespace suitkf::log
