// Finds the vendor bulk pipe in a configuration descriptor: the first interface of class 0xFF
// (vendor specific) whose alternate setting has both a bulk IN and a bulk OUT endpoint.
#pragma once

#include <cstdint>

#include "suitkf/hal/io_status.hpp"

struct libusb_config_descriptor;

namespace suitkf::linux_usb {

struct VendorBulkInterface {
  uint8_t interface_number = 0;
  uint8_t alternate_setting = 0;
  uint8_t in_endpoint = 0;   // address with bit 7 set
  uint8_t out_endpoint = 0;  // address with bit 7 clear
  uint16_t in_max_packet_size = 0;
  uint16_t out_max_packet_size = 0;
};

// kOk and *found filled, or kNotFound when no interface qualifies.
hal::IoStatus find_vendor_bulk_interface(const libusb_config_descriptor& config,
                                         VendorBulkInterface* found);

}  // namespace suitkf::linux_usb
