#include "suitkf/linux/can/can_filter.hpp"

#include "suitkf/hal/can_frame.hpp"

namespace suitkf::linux_can {

can_filter to_can_raw_filter(const CanFilter& filter) {
  const uint32_t id_mask = filter.extended ? hal::kCanExtendedIdMask : hal::kCanStandardIdMask;
  can_filter raw{};
  // CAN_EFF_FLAG in the mask makes the id format part of the match.
  raw.can_id = (filter.id & id_mask) | (filter.extended ? CAN_EFF_FLAG : 0u);
  raw.can_mask = (filter.mask & id_mask) | CAN_EFF_FLAG;
  return raw;
}

}  // namespace suitkf::linux_can
