// The receiving end of the device's calibration report (suit_link.hpp, CalibrationChunk): joins
// the chunks of one record in order. A chunk at offset 0 begins a record; a chunk that does not
// continue the record being joined (one was lost, or another record began) abandons it, and the
// next offset-0 chunk starts over, so a lost chunk costs that report and never mixes two records.
// The bytes are not interpreted here: the record's CRC and topology hash are checked by its
// decoder (firmware/calibration_record.hpp).
//
// Freestanding: no heap, no exceptions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "suitkf/protocol/suit_link.hpp"

namespace suitkf::protocol {

class CalibrationReassembly {
 public:
  // True when `chunk` completed a record: record() then holds record_size() bytes, until the
  // next chunk.
  bool add(const CalibrationChunk& chunk) {
    if (chunk.offset == 0) {
      total_ = chunk.total;
      filled_ = 0;
      complete_ = false;
    } else if (total_ == 0 || complete_ || chunk.total != total_ || chunk.offset != filled_) {
      abandon();
      return false;
    }
    if (!link_detail::valid_chunk(chunk)) {  // decode_frame never passes one; a caller might
      abandon();
      return false;
    }
    std::memcpy(bytes_ + filled_, chunk.bytes, chunk.size);
    filled_ = static_cast<uint16_t>(filled_ + chunk.size);
    if (filled_ == total_) {
      complete_ = true;
      ++records_;
      return true;
    }
    return false;
  }

  bool complete() const { return complete_; }
  const uint8_t* record() const { return bytes_; }
  size_t record_size() const { return complete_ ? total_ : 0; }
  uint32_t records() const { return records_; }      // completed since construction
  uint32_t abandoned() const { return abandoned_; }  // records given up for a missing chunk

 private:
  void abandon() {
    if (total_ != 0 && !complete_) ++abandoned_;
    total_ = 0;
    filled_ = 0;
    complete_ = false;
  }

  uint8_t bytes_[kMaxReportedRecordSize] = {};
  uint16_t total_ = 0;
  uint16_t filled_ = 0;
  bool complete_ = false;
  uint32_t records_ = 0;
  uint32_t abandoned_ = 0;
};

}  // namespace suitkf::protocol
