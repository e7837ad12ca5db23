// The suitkf log file: what `suitkf log` writes and `suitkf export` / `suitkf edit` read.
// Crash-safe by construction (docs/log_format.md): a file header, then append-only records, each
// framed by a sync word and closed by its own CRC-32C, so that after `kill -9` or a power cut
// every complete record is found again and a torn or corrupt one costs only itself.
//
//   file header (32 bytes): "SUITKFLG" | u16 version | u16 header size | u32 flags (0)
//                           | u64 created, Unix microseconds | u32 reserved | u32 CRC-32C of bytes
//                           0..27
//   record:  u32 sync 0x52464B53 ("SKFR") | u16 payload length | u8 type | u8 source
//            | u64 host receive time, Unix microseconds | payload | u32 CRC-32C of length..payload
// All little-endian.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace suitkf::log {

inline constexpr char kFileMagic[8] = {'S', 'U', 'I', 'T', 'K', 'F', 'L', 'G'};
inline constexpr uint16_t kFormatVersion = 1;
inline constexpr size_t kFileHeaderSize = 32;
inline constexpr uint32_t kRecordSync = 0x52464B53u;
inline constexpr size_t kRecordHeaderSize = 16;  // sync, length, type, source, time
inline constexpr size_t kRecordTrailerSize = 4;  // CRC
inline constexpr size_t kMaxPayloadSize = 4096;  // a suit-link wire frame is at most 325 bytes

enum class RecordType : uint8_t {
  kLinkFrame = 1,  // one suit-link wire frame as received (COBS, without the 0x00 delimiter)
  kHostEvent = 2,  // a UTF-8 line from the host: connected, disconnected, configuration sent
};

struct Record {
  RecordType type = RecordType::kLinkFrame;
  uint8_t source = 0;  // which suit, when one logger writes several into one file
  uint64_t host_time_us = 0;
  std::vector<uint8_t> payload;
};

// The bytes of one record as the writer appends them.
std::vector<uint8_t> encode_record(const Record& record);
// The bytes of the file header.
std::vector<uint8_t> encode_file_header(uint64_t created_unix_us);

}  // namespace suitkf::log
