#include "suitkf/linux/can/can_frame_codec.hpp"

#include <cstring>

namespace suitkf::linux_can {

hal::IoStatus encode_can_frame(const hal::CanFrame& in, can_frame* out) {
  const uint32_t id_mask = in.extended ? hal::kCanExtendedIdMask : hal::kCanStandardIdMask;
  if (in.error || in.dlc > hal::kCanMaxDlc || (in.id & ~id_mask) != 0) {
    return hal::IoStatus::kInvalidArgument;
  }
  std::memset(out, 0, sizeof *out);
  out->can_id = in.id | (in.extended ? CAN_EFF_FLAG : 0u) | (in.rtr ? CAN_RTR_FLAG : 0u);
  out->len = in.dlc;
  if (!in.rtr) std::memcpy(out->data, in.data, in.dlc);
  return hal::IoStatus::kOk;
}

hal::CanFrame decode_can_frame(const can_frame& in) {
  hal::CanFrame out;
  out.error = (in.can_id & CAN_ERR_FLAG) != 0;
  out.extended = !out.error && (in.can_id & CAN_EFF_FLAG) != 0;
  out.rtr = !out.error && (in.can_id & CAN_RTR_FLAG) != 0;
  if (out.error) {
    out.id = in.can_id & CAN_ERR_MASK;
  } else {
    out.id = in.can_id & (out.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  }
  out.dlc = in.len > hal::kCanMaxDlc ? hal::kCanMaxDlc : in.len;
  std::memcpy(out.data, in.data, out.dlc);
  return out;
}

}  // namespace suitkf::linux_can
