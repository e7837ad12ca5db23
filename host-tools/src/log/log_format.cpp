#include "suitkf/log/log_format.hpp"

#include "little_endian.hpp"
#include "suitkf/protocol/crc.hpp"

namespace suitkf::log {

std::vector<uint8_t> encode_file_header(uint64_t created_unix_us) {
  std::vector<uint8_t> out(kFileHeaderSize, 0);
  for (size_t i = 0; i < sizeof(kFileMagic); ++i) out[i] = static_cast<uint8_t>(kFileMagic[i]);
  store_le(out.data() + 8, kFormatVersion, 2);
  store_le(out.data() + 10, kFileHeaderSize, 2);
  store_le(out.data() + 12, 0, 4);  // flags
  store_le(out.data() + 16, created_unix_us, 8);
  const uint32_t crc = protocol::crc32c(protocol::ConstByteSpan(out.data(), 28));
  store_le(out.data() + 28, crc, 4);
  return out;
}

std::vector<uint8_t> encode_record(const Record& record) {
  const size_t n = record.payload.size();
  std::vector<uint8_t> out(kRecordHeaderSize + n + kRecordTrailerSize);
  store_le(out.data(), kRecordSync, 4);
  store_le(out.data() + 4, n, 2);
  out[6] = static_cast<uint8_t>(record.type);
  out[7] = record.source;
  store_le(out.data() + 8, record.host_time_us, 8);
  for (size_t i = 0; i < n; ++i) out[kRecordHeaderSize + i] = record.payload[i];
  // The CRC covers everything after the sync word, so a header bit flip is caught too.
  const uint32_t crc = protocol::crc32c(protocol::ConstByteSpan(out.data() + 4, 12 + n));
  store_le(out.data() + kRecordHeaderSize + n, crc, 4);
  return out;
}

}  // namespace suitkf::log
