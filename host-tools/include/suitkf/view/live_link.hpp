// Feeds a LiveFeed from a controller: connects through the logger's Transport (waiting for the
// device, reconnecting after a disconnect), sends start (and stop at the end), and turns every
// pose it sees into a view frame. Nothing is logged: `suitkf log` is for that.
#pragma once

#include <atomic>
#include <string>

#include "suitkf/logger/transport.hpp"
#include "suitkf/view/live_feed.hpp"

namespace suitkf::view {

struct LiveLinkOptions {
  std::string suit_name;  // skeleton if the device sends no hello (or to override it); "" = hello
  bool send_start = true;
};

// Runs until `stop` becomes true. Returns an empty string, or why it had to stop early (a suit
// the host does not know).
std::string run_live_link(logger::Transport& transport, const LiveLinkOptions& options,
                          LiveFeed& feed, const std::atomic<bool>& stop);

}  // namespace suitkf::view
