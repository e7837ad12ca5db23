// A host link whose "host" is the test: bytes it queues (inject) arrive at the device's next
// receive; every frame the device sends is decoded with the suit-link FrameDecoder and kept, in
// order, with the index of the loop frame it was sent in.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <deque>
#include <vector>

#include "suitkf/hal/host_link.hpp"
#include "suitkf/protocol/suit_link.hpp"

namespace suitkf::fakes {

class FakeHostLink final : public hal::HostLink {
 public:
  bool host_attached() const override { return attached_; }
  hal::IoStatus send_frame(const uint8_t* frame, size_t size) override {
    decoder_.push(protocol::ConstByteSpan(frame, size),
                  [this](const protocol::Message& m) { received_.push_back(m); });
    bytes_sent_ += size;
    return hal::IoStatus::kOk;
  }
  hal::IoResult receive(uint8_t* dst, size_t capacity, uint32_t) override {
    if (pending_.empty()) return {hal::IoStatus::kTimeout, 0};
    const size_t n = std::min(capacity, pending_.size());
    for (size_t i = 0; i < n; ++i) {
      dst[i] = pending_.front();
      pending_.pop_front();
    }
    return {hal::IoStatus::kOk, n};
  }

  void inject(const std::vector<uint8_t>& bytes) {
    pending_.insert(pending_.end(), bytes.begin(), bytes.end());
  }
  void inject_command(const protocol::Command& c) {
    uint8_t wire[protocol::kMaxWireFrameSize];
    const protocol::EncodeResult e = protocol::encode_payload(c, protocol::ByteSpan(wire));
    inject(std::vector<uint8_t>(wire, wire + e.size));
  }
  void set_attached(bool a) { attached_ = a; }

  const std::vector<protocol::Message>& received() const { return received_; }
  std::vector<protocol::Message> of_type(protocol::MessageType t) const {
    std::vector<protocol::Message> out;
    for (const auto& m : received_)
      if (m.type == t) out.push_back(m);
    return out;
  }
  const protocol::DecoderStats& decoder_stats() const { return decoder_.stats(); }
  size_t bytes_sent() const { return bytes_sent_; }

 private:
  bool attached_ = true;
  std::deque<uint8_t> pending_;
  protocol::FrameDecoder decoder_;
  std::vector<protocol::Message> received_;
  size_t bytes_sent_ = 0;
};

}  // namespace suitkf::fakes
