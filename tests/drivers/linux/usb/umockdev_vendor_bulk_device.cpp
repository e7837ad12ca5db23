#include "umockdev_vendor_bulk_device.hpp"

#include <linux/usbdevice_fs.h>
#include <sys/ioctl.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace suitkf::test {
namespace {

// Device descriptor (USB 2.0, VID 1209 PID 0001, strings 1-3, one configuration), then a
// configuration with three interfaces: 0 HID class with an interrupt IN endpoint, 1 vendor class
// with only an interrupt IN endpoint, 2 vendor class with bulk IN 0x81 and bulk OUT 0x01 of 512
// bytes. Only interface 2 qualifies as the vendor bulk pipe.
constexpr const char* kDescriptorsHex =
    "120100020000004009120100000101020301"  // device
    "090240000301008032"                    // configuration: 64 bytes, 3 interfaces
    "090400000103000000"                    // interface 0, HID class
    "07058303400001"                        //   interrupt IN 0x83
    "0904010001ff000000"                    // interface 1, vendor class
    "07058403400001"                        //   interrupt IN 0x84
    "0904020002ff000000"                    // interface 2, vendor class
    "07058102000200"                        //   bulk IN 0x81, 512 bytes
    "07050102000200";                       //   bulk OUT 0x01, 512 bytes

gboolean on_ioctl(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer self) {
  return static_cast<UmockdevVendorBulkDevice*>(self)->handle_ioctl(client) ? TRUE : FALSE;
}

usbdevfs_urb* urb_of(UMockdevIoctlData* urb_data) {
  return reinterpret_cast<usbdevfs_urb*>(urb_data->data);
}

// A string descriptor: bLength, bDescriptorType 3, then UTF-16LE (ASCII here).
std::vector<uint8_t> string_descriptor(const char* ascii) {
  std::vector<uint8_t> d{0, 3};
  for (const char* c = ascii; *c != '\0'; ++c) {
    d.push_back(static_cast<uint8_t>(*c));
    d.push_back(0);
  }
  d[0] = static_cast<uint8_t>(d.size());
  return d;
}

}  // namespace

UmockdevVendorBulkDevice::UmockdevVendorBulkDevice(UMockdevTestbed* testbed)
    : testbed_(testbed), handler_(umockdev_ioctl_base_new()) {
  g_signal_connect_after(handler_, "handle-ioctl", G_CALLBACK(on_ioctl), this);
}

UmockdevVendorBulkDevice::~UmockdevVendorBulkDevice() {
  unplug();
  g_object_unref(handler_);
  for (UMockdevIoctlData* d : pending_in_) umockdev_ioctl_data_unref(d);
  for (UMockdevIoctlData* d : completed_) umockdev_ioctl_data_unref(d);
}

void UmockdevVendorBulkDevice::plug(int address) {
  char devnode[64];
  std::snprintf(devnode, sizeof devnode, "/dev/bus/usb/001/%03d", address);
  devnode_ = devnode;
  syspath_ = "/sys/devices/pci0000:00/usb1/1-1";
  // The handler first, so that the device can be opened as soon as its uevent is seen.
  umockdev_testbed_attach_ioctl(testbed_, devnode, handler_, nullptr);
  char description[1024];
  std::snprintf(description, sizeof description,
                "P: /devices/pci0000:00/usb1/1-1\n"
                "N: bus/usb/001/%03d\n"
                "E: SUBSYSTEM=usb\n"
                "E: DEVTYPE=usb_device\n"
                "E: DRIVER=usb\n"
                "E: BUSNUM=001\n"
                "E: DEVNUM=%03d\n"
                "E: DEVNAME=/dev/bus/usb/001/%03d\n"
                "A: busnum=1\\n\n"
                "A: devnum=%d\\n\n"
                "A: bConfigurationValue=1\\n\n"
                "A: speed=480\\n\n"
                "A: idVendor=1209\\n\n"
                "A: idProduct=0001\\n\n"
                "A: manufacturer=%s\\n\n"
                "A: product=%s\\n\n"
                "A: serial=%s\\n\n"
                "H: descriptors=%s\n",
                address, address, address, address, kManufacturer, kProduct, kSerial,
                kDescriptorsHex);
  umockdev_testbed_add_from_string(testbed_, description, nullptr);
}

void UmockdevVendorBulkDevice::unplug() {
  if (syspath_.empty()) return;
  umockdev_testbed_remove_device(testbed_, syspath_.c_str());
  umockdev_testbed_detach_ioctl(testbed_, devnode_.c_str(), nullptr);
  syspath_.clear();
}

void UmockdevVendorBulkDevice::fail_claim_with(int err) {
  std::lock_guard<std::mutex> lock(mutex_);
  claim_errno_ = err;
}

void UmockdevVendorBulkDevice::fail_submit_with(int err) {
  std::lock_guard<std::mutex> lock(mutex_);
  submit_errno_ = err;
}

void UmockdevVendorBulkDevice::stall_next_in_transfer() {
  std::lock_guard<std::mutex> lock(mutex_);
  stall_next_in_ = true;
}

void UmockdevVendorBulkDevice::bind_kernel_driver(const char* name) {
  std::lock_guard<std::mutex> lock(mutex_);
  bound_driver_ = name;
}

int UmockdevVendorBulkDevice::claims() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return claims_;
}

int UmockdevVendorBulkDevice::kernel_driver_disconnects() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return disconnects_;
}

std::vector<uint8_t> UmockdevVendorBulkDevice::cleared_halts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return cleared_halts_;
}

bool UmockdevVendorBulkDevice::handle_ioctl(UMockdevIoctlClient* client) {
  std::lock_guard<std::mutex> lock(mutex_);
  UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
  const unsigned long request = umockdev_ioctl_client_get_request(client);
  switch (request) {
    case USBDEVFS_GET_CAPABILITIES: {
      UMockdevIoctlData* caps = umockdev_ioctl_data_resolve(arg, 0, sizeof(uint32_t), nullptr);
      const uint32_t value = USBDEVFS_CAP_BULK_SCATTER_GATHER | USBDEVFS_CAP_BULK_CONTINUATION |
                             USBDEVFS_CAP_NO_PACKET_SIZE_LIM | USBDEVFS_CAP_ZERO_PACKET |
                             USBDEVFS_CAP_REAP_AFTER_DISCONNECT;
      std::memcpy(caps->data, &value, sizeof value);
      umockdev_ioctl_data_unref(caps);
      umockdev_ioctl_client_complete(client, 0, 0);
      return true;
    }
    case USBDEVFS_CLAIMINTERFACE:
      if (claim_errno_ != 0) {
        umockdev_ioctl_client_complete(client, -1, claim_errno_);
      } else {
        ++claims_;
        umockdev_ioctl_client_complete(client, 0, 0);
      }
      return true;
    case USBDEVFS_RELEASEINTERFACE:
    case USBDEVFS_RESET:
    case USBDEVFS_RESETEP:
      umockdev_ioctl_client_complete(client, 0, 0);
      return true;
    case USBDEVFS_CLEAR_HALT: {
      UMockdevIoctlData* ep = umockdev_ioctl_data_resolve(arg, 0, sizeof(unsigned int), nullptr);
      unsigned int endpoint = 0;
      std::memcpy(&endpoint, ep->data, sizeof endpoint);
      umockdev_ioctl_data_unref(ep);
      cleared_halts_.push_back(static_cast<uint8_t>(endpoint));
      umockdev_ioctl_client_complete(client, 0, 0);
      return true;
    }
    case USBDEVFS_GETDRIVER: {
      if (bound_driver_.empty()) {
        umockdev_ioctl_client_complete(client, -1, ENODATA);
        return true;
      }
      UMockdevIoctlData* d =
          umockdev_ioctl_data_resolve(arg, 0, sizeof(usbdevfs_getdriver), nullptr);
      auto* gd = reinterpret_cast<usbdevfs_getdriver*>(d->data);
      std::snprintf(gd->driver, sizeof gd->driver, "%s", bound_driver_.c_str());
      umockdev_ioctl_data_unref(d);
      umockdev_ioctl_client_complete(client, 0, 0);
      return true;
    }
    case USBDEVFS_IOCTL: {
      UMockdevIoctlData* d = umockdev_ioctl_data_resolve(arg, 0, sizeof(usbdevfs_ioctl), nullptr);
      const int code = reinterpret_cast<usbdevfs_ioctl*>(d->data)->ioctl_code;
      umockdev_ioctl_data_unref(d);
      if (code == static_cast<int>(USBDEVFS_DISCONNECT) && !bound_driver_.empty()) {
        bound_driver_.clear();
        ++disconnects_;
        umockdev_ioctl_client_complete(client, 0, 0);
      } else {
        umockdev_ioctl_client_complete(client, -1, ENODATA);
      }
      return true;
    }
    case USBDEVFS_SUBMITURB:
      submit(client);
      return true;
    case USBDEVFS_REAPURB:
    case USBDEVFS_REAPURBNDELAY:
      reap(client);
      return true;
    case USBDEVFS_DISCARDURB:
      discard(client);
      return true;
    default:
      std::fprintf(stderr, "umockdev bulk device: unhandled ioctl 0x%lx\n", request);
      return false;
  }
}

void UmockdevVendorBulkDevice::submit(UMockdevIoctlClient* client) {
  if (submit_errno_ != 0) {
    umockdev_ioctl_client_complete(client, -1, submit_errno_);
    return;
  }
  UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
  UMockdevIoctlData* urb_data = umockdev_ioctl_data_resolve(arg, 0, sizeof(usbdevfs_urb), nullptr);
  usbdevfs_urb* urb = urb_of(urb_data);
  if (urb->buffer_length > 0) {
    // Makes urb->buffer point at a local copy that is written back when the URB is reaped.
    UMockdevIoctlData* buffer = umockdev_ioctl_data_resolve(
        urb_data, offsetof(usbdevfs_urb, buffer), static_cast<gsize>(urb->buffer_length), nullptr);
    umockdev_ioctl_data_unref(buffer);  // the URB data keeps its child alive
  }
  umockdev_ioctl_client_complete(client, 0, 0);

  if (urb->type == USBDEVFS_URB_TYPE_CONTROL) {
    answer_control(urb_data);
  } else if (urb->endpoint == kOutEndpoint) {
    out_packet(static_cast<const uint8_t*>(urb->buffer), urb->buffer_length);
    complete(urb_data, 0, urb->buffer_length);
  } else if (urb->endpoint == kInEndpoint && stall_next_in_) {
    stall_next_in_ = false;
    complete(urb_data, -EPIPE, 0);
  } else if (urb->endpoint == kInEndpoint) {
    pending_in_.push_back(urb_data);
  } else {
    complete(urb_data, -EPIPE, 0);  // no such endpoint: the device stalls it
  }
  serve_pending_in();
}

void UmockdevVendorBulkDevice::answer_control(UMockdevIoctlData* urb_data) {
  usbdevfs_urb* urb = urb_of(urb_data);
  auto* buffer = static_cast<uint8_t*>(urb->buffer);
  const int request_type = buffer[0];
  const int request = buffer[1];
  const int descriptor_type = buffer[3];
  const int index = buffer[2];
  const int length = buffer[6] | (buffer[7] << 8);
  if (request_type != 0x80 || request != 0x06 || descriptor_type != 0x03) {
    complete(urb_data, -EPIPE, 0);  // only GET_DESCRIPTOR(string) is supported
    return;
  }
  std::vector<uint8_t> answer;
  if (index == 0) answer = {4, 3, 0x09, 0x04};  // language 0x0409, US English
  if (index == 1) answer = string_descriptor(kManufacturer);
  if (index == 2) answer = string_descriptor(kProduct);
  if (index == 3) answer = string_descriptor(kSerial);
  if (answer.empty()) {
    complete(urb_data, -EPIPE, 0);
    return;
  }
  const int n = std::min<int>(length, static_cast<int>(answer.size()));
  std::memcpy(buffer + 8, answer.data(), static_cast<size_t>(n));
  complete(urb_data, 0, n);  // actual_length counts the data stage only, as usbfs does
}

// USB bulk semantics: a packet shorter than the max packet size (or empty) ends the transfer.
void UmockdevVendorBulkDevice::out_packet(const uint8_t* data, int length) {
  out_transfer_.insert(out_transfer_.end(), data, data + length);
  if (length % kMaxPacketSize != 0 || length == 0) {
    echo_queue_.push_back(std::move(out_transfer_));
    out_transfer_.clear();
  }
}

void UmockdevVendorBulkDevice::serve_pending_in() {
  while (!pending_in_.empty() && !echo_queue_.empty()) {
    UMockdevIoctlData* urb_data = pending_in_.front();
    pending_in_.pop_front();
    usbdevfs_urb* urb = urb_of(urb_data);
    std::vector<uint8_t>& transfer = echo_queue_.front();
    const size_t capacity = static_cast<size_t>(urb->buffer_length);
    const size_t n = std::min(capacity, transfer.size());
    if (n > 0) std::memcpy(urb->buffer, transfer.data(), n);
    int status = 0;
    if (transfer.size() > capacity && capacity % kMaxPacketSize != 0) {
      status = -EOVERFLOW;  // the device sent a packet larger than the space left: babble
      echo_queue_.pop_front();
    } else if (transfer.size() > capacity) {
      transfer.erase(transfer.begin(), transfer.begin() + static_cast<std::ptrdiff_t>(n));
    } else {
      echo_queue_.pop_front();
    }
    complete(urb_data, status, static_cast<int>(n));
  }
}

void UmockdevVendorBulkDevice::complete(UMockdevIoctlData* urb_data, int status,
                                        int actual_length) {
  usbdevfs_urb* urb = urb_of(urb_data);
  urb->status = status;
  urb->actual_length = actual_length;
  completed_.push_back(urb_data);
}

void UmockdevVendorBulkDevice::reap(UMockdevIoctlClient* client) {
  if (completed_.empty()) {
    umockdev_ioctl_client_complete(client, -1, EAGAIN);
    return;
  }
  UMockdevIoctlData* urb_data = completed_.front();
  completed_.pop_front();
  UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
  UMockdevIoctlData* urb_ptr = umockdev_ioctl_data_resolve(arg, 0, sizeof(void*), nullptr);
  umockdev_ioctl_data_set_ptr(urb_ptr, 0, urb_data);  // hands the client its own URB address
  umockdev_ioctl_data_unref(urb_ptr);
  umockdev_ioctl_data_unref(urb_data);
  umockdev_ioctl_client_complete(client, 0, 0);
}

// libusb discards a URB when its transfer times out; it is reaped with -ENOENT.
void UmockdevVendorBulkDevice::discard(UMockdevIoctlClient* client) {
  UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
  const gulong client_addr = reinterpret_cast<gulong>(*reinterpret_cast<void**>(arg->data));
  auto it = std::find_if(pending_in_.begin(), pending_in_.end(),
                         [&](UMockdevIoctlData* d) { return d->client_addr == client_addr; });
  if (it == pending_in_.end()) {
    umockdev_ioctl_client_complete(client, -1, EINVAL);
    return;
  }
  UMockdevIoctlData* urb_data = *it;
  pending_in_.erase(it);
  complete(urb_data, -ENOENT, 0);
  umockdev_ioctl_client_complete(client, 0, 0);
}

}  // namespace suitkf::test
