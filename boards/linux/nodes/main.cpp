// suitkf-can-nodes: the suit's sensor nodes on a CAN interface, playing a real recording. Every
// SYNC (0x080) from the controller is answered by every node with its next orientation frame;
// every node sends a boot-up heartbeat at start and an operational one every --heartbeat-every
// SYNCs (10 by default: 10 Hz at 100 Hz). Ends when the rows are used up (unless --loop), on
// SIGTERM or SIGINT, and prints what it did.
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "recording_nodes.hpp"
#include "suitkf/linux/can/socket_can_port.hpp"
#include "suitkf/sensors/suit_can.hpp"

namespace {

using namespace suitkf;
namespace suit_can = sensors::suit_can;

constexpr const char* kUsage =
    "usage: suitkf-can-nodes --can IFACE --recording CSV [--first-row R] [--rows N] [--loop]\n"
    "                        [--heartbeat-every K]\n";

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

struct Options {
  std::string iface, csv;
  int first_row = 0, rows = 0, heartbeat_every = 10;
  bool loop = false;
};

bool parse(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--loop") {
      o->loop = true;
    } else if (a == "--can" && has_value) {
      o->iface = argv[++i];
    } else if (a == "--recording" && has_value) {
      o->csv = argv[++i];
    } else if ((a == "--first-row" || a == "--rows" || a == "--heartbeat-every") && has_value) {
      char* end = nullptr;
      const long v = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || v < 0 || v > 100000000) return false;
      (a == "--first-row" ? o->first_row
       : a == "--rows"    ? o->rows
                          : o->heartbeat_every) = static_cast<int>(v);
    } else {
      return false;
    }
  }
  return !o->iface.empty() && !o->csv.empty();
}

bool send_all(linux_can::SocketCanPort& port, const std::vector<hal::CanFrame>& frames,
              uint64_t* failures) {
  bool ok = true;
  for (const hal::CanFrame& f : frames) {
    if (port.send(f, 10) != hal::IoStatus::kOk) {
      ++*failures;
      ok = false;
    }
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, &o)) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  linux_board::RecordingNodes nodes;
  std::string error;
  if (!nodes.load(o.csv, o.first_row, o.rows, &error)) {
    std::fprintf(stderr, "suitkf-can-nodes: %s\n", error.c_str());
    return 1;
  }
  linux_can::KernelCanSocketFactory factory;
  linux_can::SocketCanConfig config;
  config.interface = o.iface;
  config.filters = {{suit_can::kSyncId, 0x7FF, false}};  // only the controller's SYNC
  config.error_mask = 0;
  linux_can::SocketCanPort port(factory, config);
  const hal::IoStatus opened = port.open();
  if (opened != hal::IoStatus::kOk) {
    std::fprintf(stderr, "suitkf-can-nodes: %s: %s\n", o.iface.c_str(), hal::to_string(opened));
    return 1;
  }
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);

  std::vector<hal::CanFrame> frames;
  uint64_t syncs = 0, sent = 0, failures = 0, downs = 0;
  nodes.heartbeats(static_cast<uint8_t>(suit_can::NodeState::kBootUp), &frames);
  send_all(port, frames, &failures);
  std::fprintf(stderr, "suitkf-can-nodes: %d nodes on %s, %d rows\n", nodes.node_count(),
               o.iface.c_str(), nodes.rows());

  while (!g_stop) {
    hal::CanFrame f;
    hal::TimeUs arrival = 0;
    const hal::IoStatus s = port.receive(&f, &arrival, 200);
    if (s == hal::IoStatus::kTimeout) continue;
    if (s == hal::IoStatus::kDisconnected) {
      // Real nodes outlive their controller's interface going down: wait for it to come back
      // and answer the SYNCs again (the board's fault tests take vcan0 down and up).
      std::fprintf(stderr, "suitkf-can-nodes: %s went down\n", o.iface.c_str());
      ++downs;
      while (!g_stop && port.reconnect() != hal::IoStatus::kOk) usleep(100000);
      if (!g_stop) std::fprintf(stderr, "suitkf-can-nodes: %s is back\n", o.iface.c_str());
      continue;
    }
    suit_can::Message m;
    if (s != hal::IoStatus::kOk || suit_can::decode(f, &m) != sensors::DecodeStatus::kOk ||
        m.kind != suit_can::MessageKind::kSync) {
      continue;
    }
    ++syncs;
    if (!nodes.next_frames(o.loop, &frames)) break;
    send_all(port, frames, &failures);
    sent += frames.size();
    if (o.heartbeat_every > 0 && syncs % static_cast<uint64_t>(o.heartbeat_every) == 0) {
      nodes.heartbeats(static_cast<uint8_t>(suit_can::NodeState::kOperational), &frames);
      send_all(port, frames, &failures);
    }
  }
  std::fprintf(stderr,
               "suitkf-can-nodes: %llu SYNC answered, %llu orientation frames sent, %llu sends "
               "failed, the bus went down %llu times\n",
               static_cast<unsigned long long>(syncs), static_cast<unsigned long long>(sent),
               static_cast<unsigned long long>(failures), static_cast<unsigned long long>(downs));
  return 0;
}
