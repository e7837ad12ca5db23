// The suit the Linux board runs: boards/common's kSuit, the one definition the MCU boards, the
// simulator and the tests share.
#pragma once

#include "suitkf/boards/suit_definition.hpp"

namespace suitkf::linux_board {

inline firmware::SuitConfig linux_suit() { return boards::kSuit; }

}  // namespace suitkf::linux_board
