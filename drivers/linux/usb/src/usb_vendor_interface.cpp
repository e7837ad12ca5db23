#include "suitkf/linux/usb/usb_vendor_interface.hpp"

#include <libusb.h>

namespace suitkf::linux_usb {
namespace {

bool is_bulk(const libusb_endpoint_descriptor& ep) {
  return (ep.bmAttributes & LIBUSB_TRANSFER_TYPE_MASK) == LIBUSB_TRANSFER_TYPE_BULK;
}

// wMaxPacketSize bits 11-12 are high-bandwidth multipliers (never set for bulk); keep the size.
uint16_t packet_size(const libusb_endpoint_descriptor& ep) { return ep.wMaxPacketSize & 0x07FF; }

bool take_bulk_pair(const libusb_interface_descriptor& alt, VendorBulkInterface* out) {
  VendorBulkInterface candidate;
  candidate.interface_number = alt.bInterfaceNumber;
  candidate.alternate_setting = alt.bAlternateSetting;
  for (int e = 0; e < alt.bNumEndpoints; ++e) {
    const libusb_endpoint_descriptor& ep = alt.endpoint[e];
    if (!is_bulk(ep)) continue;
    const bool in = (ep.bEndpointAddress & LIBUSB_ENDPOINT_DIR_MASK) == LIBUSB_ENDPOINT_IN;
    if (in && candidate.in_endpoint == 0) {
      candidate.in_endpoint = ep.bEndpointAddress;
      candidate.in_max_packet_size = packet_size(ep);
    } else if (!in && candidate.out_endpoint == 0) {
      candidate.out_endpoint = ep.bEndpointAddress;
      candidate.out_max_packet_size = packet_size(ep);
    }
  }
  // Endpoint 0 is the control pipe, so 0 means "none found" for either direction.
  if (candidate.in_endpoint == 0 || candidate.out_endpoint == 0) return false;
  *out = candidate;
  return true;
}

}  // namespace

hal::IoStatus find_vendor_bulk_interface(const libusb_config_descriptor& config,
                                         VendorBulkInterface* found) {
  for (int i = 0; i < config.bNumInterfaces; ++i) {
    const libusb_interface& iface = config.interface[i];
    for (int a = 0; a < iface.num_altsetting; ++a) {
      const libusb_interface_descriptor& alt = iface.altsetting[a];
      if (alt.bInterfaceClass != LIBUSB_CLASS_VENDOR_SPEC) continue;
      if (take_bulk_pair(alt, found)) return hal::IoStatus::kOk;
    }
  }
  return hal::IoStatus::kNotFound;
}

}  // namespace suitkf::linux_usb
