// What the FunctionFS link writes to ep0 (the kernel's Documentation/usb/functionfs.rst,
// include/uapi/linux/usb/functionfs.h): one vendor-class interface (0xFF) with a bulk OUT and a
// bulk IN endpoint, 64-byte packets at full speed and 512 at high speed, and its name. The host
// finds the endpoints from this interface's descriptors (the UDC assigns the addresses; on
// dummy_hcd OUT becomes 0x02), which is what the logger's libusb transport does.
// ep1 is then the OUT endpoint (host to board), ep2 the IN endpoint.
#pragma once

#include <cstddef>

namespace suitkf::linux_board {

// The two blobs, in the v2 descriptor format and the strings format, ready for ep0.
struct FfsBlobs {
  unsigned char descriptors[128];
  size_t descriptors_size = 0;
  unsigned char strings[64];
  size_t strings_size = 0;
};

FfsBlobs make_ffs_blobs();

}  // namespace suitkf::linux_board
