// guest_peers MODE PATH: one of the gadget-side echo peers (peers.hpp), chosen by MODE.
#include <cstdio>
#include <cstring>

#include "peers.hpp"

int main(int argc, char** argv) {
  namespace p = suitkf::guest_peers;
  if (argc == 3 && std::strcmp(argv[1], "acm") == 0) return p::run_acm_echo(argv[2]);
  if (argc == 3 && std::strcmp(argv[1], "hid") == 0) return p::run_hid_echo(argv[2]);
  if (argc == 3 && std::strcmp(argv[1], "ffs") == 0) return p::run_ffs_echo(argv[2]);
  std::fprintf(stderr, "usage: guest_peers acm /dev/ttyGS0 | hid /dev/hidg0 | ffs FFS_DIR\n");
  return 2;
}
