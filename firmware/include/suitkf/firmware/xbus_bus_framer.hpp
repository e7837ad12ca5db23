// Xbus framing for several sensors on one UART: each MTData2 message carries, in its bus
// identifier (BID), the sensor that sent it, the way the Xsens Xbus Master addressed its MTx
// strings (BID 1..N; 0xFF is the master itself). drivers/sensors/xbus.hpp decodes the MTData2
// payload (xbus::parse_mtdata2, used here unchanged), but its Decoder accepts BID 0xFF only, so
// the few lines of framing (preamble, BID, MID, LEN, checksum) are repeated here with the BID
// kept. Once xbus::Decoder accepts a BID range and reports it, this file reduces to that call.
//
// Not confirmed from Xsens documents in this session: whether the Xbus Master streams one
// MTData2 per sensor with its BID or bundles all sensors into one message; one message per
// sensor is what this bus carries.
#pragma once

#include <cstddef>
#include <cstdint>

#include "suitkf/sensors/xbus.hpp"

namespace suitkf::firmware {

inline constexpr size_t kXbusFramerCapacity = 128;  // an MTData2 of q, rate and time is 46 bytes

struct XbusBusCounters {
  uint32_t messages = 0;       // MTData2 decoded
  uint32_t garbage_bytes = 0;  // dropped while hunting for the preamble
  uint32_t bad_frames = 0;     // bad checksum, impossible length, malformed or invalid MTData2
  uint32_t ignored = 0;        // valid messages that are not MTData2
};

class XbusBusFramer {
 public:
  size_t write(const uint8_t* data, size_t n) { return buf_.write(data, n); }
  size_t room() const { return buf_.room(); }

  // kOk with *bid and *out for one MTData2; an error for one rejected frame (one byte dropped, so
  // a frame that started inside it is still found); kNeedMore when nothing complete is buffered.
  sensors::DecodeStatus poll(uint8_t* bid, sensors::OrientationSample* out) {
    using sensors::DecodeStatus;
    namespace xbus = sensors::xbus;
    for (;;) {
      const uint8_t* b = buf_.data();
      const size_t n = buf_.size();
      size_t skip = 0;
      while (skip < n && b[skip] != xbus::kPreamble) ++skip;
      if (skip > 0) {
        counters_.garbage_bytes += static_cast<uint32_t>(skip);
        buf_.consume(skip);
        continue;
      }
      if (n < 4) return DecodeStatus::kNeedMore;
      const size_t len = b[3];  // the extended form (0xFF) is longer than any sample message
      const size_t total = 4 + len + 1;
      if (len == xbus::kExtendedLength || total > kXbusFramerCapacity) {
        return reject(DecodeStatus::kBadLength);
      }
      if (n < total) return DecodeStatus::kNeedMore;
      uint8_t sum = 0;
      for (size_t k = 1; k < total; ++k) sum = static_cast<uint8_t>(sum + b[k]);
      if (sum != 0) return reject(DecodeStatus::kBadChecksum);
      if (b[2] != xbus::kMidMtData2) {
        ++counters_.ignored;
        buf_.consume(total);
        continue;
      }
      const uint8_t id = b[1];
      const DecodeStatus st = xbus::parse_mtdata2(b + 4, len, out);
      buf_.consume(total);
      if (st != DecodeStatus::kOk) {
        ++counters_.bad_frames;
        return st;
      }
      ++counters_.messages;
      *bid = id;
      return DecodeStatus::kOk;
    }
  }

  const XbusBusCounters& counters() const { return counters_; }

 private:
  sensors::DecodeStatus reject(sensors::DecodeStatus s) {
    buf_.consume(1);
    ++counters_.bad_frames;
    return s;
  }

  sensors::detail::ByteBuffer<kXbusFramerCapacity> buf_;
  XbusBusCounters counters_;
};

// An MTData2 message from sensor `bid`: xbus::encode_mtdata2 (which writes BID 0xFF) with the BID
// replaced and the checksum corrected. For simulators and tests.
inline sensors::xbus::EncodeResult encode_mtdata2_from(uint8_t bid,
                                                       const sensors::OrientationSample& s,
                                                       uint8_t* out, size_t cap) {
  sensors::xbus::EncodeResult r = sensors::xbus::encode_mtdata2(s, out, cap);
  if (r.status != sensors::DecodeStatus::kOk) return r;
  // The checksum makes the byte sum after the preamble 0 mod 256: move it by the BID's change.
  out[r.size - 1] = static_cast<uint8_t>(out[r.size - 1] + out[1] - bid);
  out[1] = bid;
  return r;
}

}  // namespace suitkf::firmware
