// The gadget-side echo peers that the guest's /init starts (tests/guest/README.md). Each runs
// until the guest powers off and survives the gadget being unbound and rebound (gadget_env.hpp's
// unplug/replug): a failing file is closed and reopened after a short pause.
#pragma once

#include <cstddef>

namespace suitkf::guest_peers {

// /dev/ttyGS0 in raw mode: every byte read is written back.
int run_acm_echo(const char* tty_path);
// /dev/hidg0: every 64-byte output report read is written back as an input report.
int run_hid_echo(const char* hidg_path);
// A mounted FunctionFS instance: writes the vendor interface's descriptors and strings to ep0,
// serves ep0's events and echoes every bulk OUT transfer back on bulk IN.
int run_ffs_echo(const char* ffs_dir);

// Writes all of data, retrying short writes and EINTR; false on any other error.
bool write_all(int fd, const void* data, size_t size);
void pause_ms(long ms);
// Prints "guest_peers[mode]: what: strerror(errno)" on stderr (the guest console).
void report_errno(const char* mode, const char* what);

}  // namespace suitkf::guest_peers
