#include "suitkf/boards/linux/ffs_descriptors.hpp"

#include <endian.h>
#include <linux/usb/ch9.h>
#include <linux/usb/functionfs.h>

#include <cstring>
#include <initializer_list>

namespace suitkf::linux_board {
namespace {

struct __attribute__((packed)) VendorInterface {
  usb_interface_descriptor intf;
  usb_endpoint_descriptor_no_audio bulk_out;
  usb_endpoint_descriptor_no_audio bulk_in;
};

struct __attribute__((packed)) Descriptors {
  usb_functionfs_descs_head_v2 header;
  __le32 fs_count;
  __le32 hs_count;
  VendorInterface fs;
  VendorInterface hs;
};

constexpr char kName[] = "suitkf link";

struct __attribute__((packed)) Strings {
  usb_functionfs_strings_head header;
  __le16 language;
  char name[sizeof kName];
};

VendorInterface vendor_interface(unsigned packet) {
  VendorInterface d{};
  d.intf.bLength = sizeof d.intf;
  d.intf.bDescriptorType = USB_DT_INTERFACE;
  d.intf.bNumEndpoints = 2;
  d.intf.bInterfaceClass = USB_CLASS_VENDOR_SPEC;
  d.intf.iInterface = 1;
  for (auto* ep : {&d.bulk_out, &d.bulk_in}) {
    ep->bLength = sizeof *ep;
    ep->bDescriptorType = USB_DT_ENDPOINT;
    ep->bmAttributes = USB_ENDPOINT_XFER_BULK;
    ep->wMaxPacketSize = htole16(packet);
  }
  d.bulk_out.bEndpointAddress = 0x02 | USB_DIR_OUT;
  d.bulk_in.bEndpointAddress = 0x01 | USB_DIR_IN;
  return d;
}

}  // namespace

FfsBlobs make_ffs_blobs() {
  static_assert(sizeof(Descriptors) <= sizeof(FfsBlobs::descriptors), "descriptor blob");
  static_assert(sizeof(Strings) <= sizeof(FfsBlobs::strings), "strings blob");
  static_assert(sizeof kName == sizeof "suitkf link", "name");
  Descriptors d{};
  d.header.magic = htole32(FUNCTIONFS_DESCRIPTORS_MAGIC_V2);
  d.header.length = htole32(sizeof d);
  d.header.flags = htole32(FUNCTIONFS_HAS_FS_DESC | FUNCTIONFS_HAS_HS_DESC);
  d.fs_count = htole32(3);
  d.hs_count = htole32(3);
  d.fs = vendor_interface(64);
  d.hs = vendor_interface(512);
  Strings s{};
  s.header.magic = htole32(FUNCTIONFS_STRINGS_MAGIC);
  s.header.length = htole32(sizeof s);
  s.header.str_count = htole32(1);
  s.header.lang_count = htole32(1);
  s.language = htole16(0x0409);
  std::memcpy(s.name, kName, sizeof kName);
  FfsBlobs b;
  std::memcpy(b.descriptors, &d, sizeof d);
  b.descriptors_size = sizeof d;
  std::memcpy(b.strings, &s, sizeof s);
  b.strings_size = sizeof s;
  return b;
}

}  // namespace suitkf::linux_board
