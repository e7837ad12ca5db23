// Runs qemu-system-arm with the image's two UARTs on Unix sockets this process serves: the
// sensor UART gets a prepared byte stream, the host-link UART gets the host's bytes and its
// output is captured until QEMU exits (the image ends itself through semihosting). Shared by
// the firmware QEMU tests (tests/firmware/qemu_runner) and suitkf sim.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace suitkf::simrun {

struct QemuRun {
  std::string qemu = "qemu-system-arm";
  std::string machine;  // -M
  std::string elf;
  std::string work_dir;  // for the sockets
  std::vector<uint8_t> sensor_bytes;
  std::vector<uint8_t> host_bytes;  // sent to the host-link UART once connected
  // Holds the host bytes back this long while the sensor bytes flow, as a loaded machine may:
  // the image's sensor ring is then full, its interrupt masked, when Start arrives (issue 8).
  int host_delay_ms = 0;
  int timeout_s = 60;
  // Where QEMU's stdout and stderr (the image's semihosting output) go: "" inherits them.
  std::string console_path;
};

struct QemuResult {
  bool started = false;
  int exit_status = -1;  // QEMU's exit status (the image's semihosting exit code)
  bool timed_out = false;
  std::vector<uint8_t> host_output;
  double wall_s = 0;
  std::string error;
};

QemuResult run_qemu(const QemuRun& run);

}  // namespace suitkf::simrun
