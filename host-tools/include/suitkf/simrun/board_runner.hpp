// Where the simulated sensors' bytes go: the real firmware. An MCU image runs in
// qemu-system-arm with the sensor bus on UART0 and the host link on UART1 (qemu_process.hpp);
// "host" and "host-fixed" run the same loop built for the host (host_board.hpp). Each board
// runs the suit's loop at boards::kSuitRateHz (boards/common/board_loop_config.hpp).
//
// "linux" starts suitkf-linux-board (boards/linux) on this host, its sensor bus fed over TCP at
// the loop rate and its host link on TCP (linux_board.hpp); it runs the loop in double.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace suitkf::simrun {

enum class BoardKind { kQemu, kHost, kLinux };

struct BoardInfo {
  const char* name;
  BoardKind kind;
  const char* qemu_machine;  // kQemu: -M
  const char* scalar;        // the filter's arithmetic: "float" or "fixed"
};

const std::vector<BoardInfo>& known_boards();
const BoardInfo* find_board(const std::string& name);  // nullptr if unknown
double board_rate_hz(const BoardInfo& board);

struct BoardRunOptions {
  std::string elf;  // kQemu: the image (suitkf-BOARD.elf); kLinux: suitkf-linux-board
  std::string qemu = "qemu-system-arm";
  std::string work_dir;  // kQemu: sockets and the console file
  int timeout_s = 600;
  uint32_t max_frames = 1000000;  // kHost: a bound on the run
  // kLinux: the sensor bytes are served one frame per period of rate_hz (frame k ends at
  // sensor_frame_ends[k]), and the board runs `frames` frames after Start.
  std::vector<size_t> sensor_frame_ends;
  double rate_hz = 100;
  uint32_t frames = 0;
  int priority = 0;  // kLinux: > 0 runs the board's loop SCHED_FIFO at it (--priority)
  // kHost, an experiment: the loop with LoopConfig::heading_alignment on (off on the boards).
  bool heading_alignment = false;
};

struct BoardRun {
  std::string error;                  // empty on success
  std::vector<uint8_t> device_bytes;  // everything the device sent on its host link
  double wall_s = 0;
  std::string console;  // kQemu: what the image printed through semihosting
  int exit_status = 0;  // kQemu: QEMU's (the image's) exit status
};

// Runs the board on the sensor stream, with `host_bytes` sent to its host link first.
BoardRun run_board(const BoardInfo& board, const BoardRunOptions& options,
                   const std::vector<uint8_t>& sensor_bytes,
                   const std::vector<uint8_t>& host_bytes);

// Where the build puts a board's image for the QEMU tests: BUILD/mcu/board-NAME/suitkf-NAME.elf;
// for linux, the suitkf-linux-board program beside the running one (else BUILD/bin).
std::string default_image_path(const std::string& build_dir, const BoardInfo& board);

}  // namespace suitkf::simrun
