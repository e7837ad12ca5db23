// hal::CanFrame <-> struct can_frame and the filter conversion, against linux/can.h's layout.
#include "suitkf/linux/can/can_frame_codec.hpp"

#include <gtest/gtest.h>
#include <linux/can/error.h>

#include "can_raw_contract_peer.hpp"
#include "suitkf/linux/can/can_filter.hpp"

namespace suitkf {
namespace {

using hal::CanFrame;
using hal::IoStatus;

TEST(CanFrameCodec, RoundTripsEveryIdFormat) {
  for (const bool extended : {false, true}) {
    for (const bool rtr : {false, true}) {
      CanFrame in;
      in.id = extended ? 0x1FFFFFFFu : 0x7FFu;
      in.extended = extended;
      in.rtr = rtr;
      in.dlc = 8;
      for (uint8_t i = 0; i < 8; ++i) in.data[i] = static_cast<uint8_t>(i + 1);
      can_frame raw{};
      ASSERT_EQ(linux_can::encode_can_frame(in, &raw), IoStatus::kOk);
      EXPECT_EQ((raw.can_id & CAN_EFF_FLAG) != 0, extended);
      EXPECT_EQ((raw.can_id & CAN_RTR_FLAG) != 0, rtr);
      const CanFrame out = linux_can::decode_can_frame(raw);
      EXPECT_EQ(out.id, in.id);
      EXPECT_EQ(out.extended, extended);
      EXPECT_EQ(out.rtr, rtr);
      EXPECT_EQ(out.dlc, 8);
      EXPECT_FALSE(out.error);
      if (!rtr) EXPECT_EQ(out.data[7], 8);
    }
  }
}

TEST(CanFrameCodec, ErrorFrameKeepsItsClassBitsAndDetails) {
  can_frame raw{};
  raw.can_id = CAN_ERR_FLAG | CAN_ERR_PROT | CAN_ERR_BUSERROR;
  raw.len = CAN_ERR_DLC;
  raw.data[2] = CAN_ERR_PROT_BIT;
  const CanFrame f = linux_can::decode_can_frame(raw);
  EXPECT_TRUE(f.error);
  EXPECT_FALSE(f.extended);  // CAN_ERR_FLAG is not the extended-format flag
  EXPECT_EQ(f.id, static_cast<uint32_t>(CAN_ERR_PROT | CAN_ERR_BUSERROR));
  EXPECT_EQ(f.data[2], CAN_ERR_PROT_BIT);
}

TEST(CanFilterConversion, MatchesByTheKernelRuleOnlyItsOwnIdFormat) {
  const can_filter standard = linux_can::to_can_raw_filter({0x120, 0x7F0, false});
  EXPECT_TRUE(test::can_raw_filter_matches(standard, 0x12F));
  EXPECT_FALSE(test::can_raw_filter_matches(standard, 0x130));
  EXPECT_FALSE(test::can_raw_filter_matches(standard, 0x12F | CAN_EFF_FLAG));
  EXPECT_TRUE(test::can_raw_filter_matches(standard, 0x12F | CAN_RTR_FLAG));
  const can_filter any_extended = linux_can::to_can_raw_filter({0, 0, true});
  EXPECT_TRUE(test::can_raw_filter_matches(any_extended, 0x1234567 | CAN_EFF_FLAG));
  EXPECT_FALSE(test::can_raw_filter_matches(any_extended, 0x123));
}

}  // namespace
}  // namespace suitkf
