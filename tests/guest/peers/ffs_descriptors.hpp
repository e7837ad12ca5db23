// What the FunctionFS peer writes to ep0 (the kernel's Documentation/usb/functionfs.rst and
// include/uapi/linux/usb/functionfs.h): one vendor-class interface with a bulk OUT and a bulk IN
// endpoint, at full speed (64-byte packets) and high speed (512), and its one string.
//
// The host sees the addresses the UDC assigns, not the ones written here. /init binds this
// function first, so dummy_hcd gives it its first bulk IN, ep1in-bulk (0x81), and its first bulk
// OUT, ep2out-bulk (0x02): see kGuestBulkOutEndpoint in gadget_env.hpp for why 0x01 cannot be
// had. FUNCTIONFS_VIRTUAL_ADDR would show the written numbers, but 6.1's f_fs then fails
// SET_CONFIGURATION (config_ep_by_speed looks the descriptor up by the hardware address: -EIO).
#pragma once

#include <endian.h>
#include <linux/usb/ch9.h>
#include <linux/usb/functionfs.h>

namespace suitkf::guest_peers {

inline constexpr unsigned kFullSpeedBulkPacket = 64;
inline constexpr unsigned kHighSpeedBulkPacket = 512;

struct __attribute__((packed)) VendorInterfaceDescriptors {
  usb_interface_descriptor intf;
  usb_endpoint_descriptor_no_audio bulk_out;
  usb_endpoint_descriptor_no_audio bulk_in;
};

struct __attribute__((packed)) FfsDescriptors {
  usb_functionfs_descs_head_v2 header;
  __le32 fs_count;
  __le32 hs_count;
  VendorInterfaceDescriptors fs;
  VendorInterfaceDescriptors hs;
};

inline constexpr char kVendorInterfaceString[] = "suitkf vendor bulk";

struct __attribute__((packed)) FfsStrings {
  usb_functionfs_strings_head header;
  __le16 language;
  char interface_name[sizeof kVendorInterfaceString];
};

inline VendorInterfaceDescriptors vendor_interface(unsigned packet) {
  VendorInterfaceDescriptors d{};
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

inline FfsDescriptors ffs_descriptors() {
  FfsDescriptors d{};
  d.header.magic = htole32(FUNCTIONFS_DESCRIPTORS_MAGIC_V2);
  d.header.length = htole32(sizeof d);
  d.header.flags = htole32(FUNCTIONFS_HAS_FS_DESC | FUNCTIONFS_HAS_HS_DESC);
  d.fs_count = htole32(3);
  d.hs_count = htole32(3);
  d.fs = vendor_interface(kFullSpeedBulkPacket);
  d.hs = vendor_interface(kHighSpeedBulkPacket);
  return d;
}

inline FfsStrings ffs_strings() {
  FfsStrings s{};
  s.header.magic = htole32(FUNCTIONFS_STRINGS_MAGIC);
  s.header.length = htole32(sizeof s);
  s.header.str_count = htole32(1);
  s.header.lang_count = htole32(1);
  s.language = htole16(0x0409);
  for (size_t i = 0; i < sizeof kVendorInterfaceString; ++i) {
    s.interface_name[i] = kVendorInterfaceString[i];
  }
  return s;
}

}  // namespace suitkf::guest_peers
