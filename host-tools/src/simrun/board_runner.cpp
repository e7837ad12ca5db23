#include "suitkf/simrun/board_runner.hpp"

#include <chrono>
#include <fstream>
#include <sstream>

#include "suitkf/boards/suit_definition.hpp"
#include "suitkf/simrun/host_board.hpp"
#include "suitkf/simrun/linux_board.hpp"
#include "suitkf/simrun/qemu_process.hpp"
#include "suitkf/simrun/subprocess.hpp"

namespace suitkf::simrun {
namespace {

BoardRun run_on_qemu(const BoardInfo& board, const BoardRunOptions& o,
                     const std::vector<uint8_t>& sensor_bytes,
                     const std::vector<uint8_t>& host_bytes) {
  BoardRun out;
  if (!std::ifstream(o.elf)) {
    out.error = "no image " + o.elf + " (build it: cmake -S boards -B build/" + board.name +
                " --toolchain cmake/toolchains/" +
                (std::string(board.scalar) == "float" ? "cortex-m4f" : "cortex-m3") +
                ".cmake -DSUITKF_BOARD=" + board.name + " && cmake --build build/" + board.name +
                ", or give --elf)";
    return out;
  }
  QemuRun q;
  q.qemu = o.qemu;
  q.machine = board.qemu_machine;
  q.elf = o.elf;
  q.work_dir = o.work_dir;
  q.timeout_s = o.timeout_s;
  q.sensor_bytes = sensor_bytes;
  q.host_bytes = host_bytes;
  q.console_path = o.work_dir + "/qemu-console.txt";
  const QemuResult r = run_qemu(q);
  std::ostringstream console;
  console << std::ifstream(q.console_path).rdbuf();
  out.console = console.str();
  out.device_bytes = r.host_output;
  out.wall_s = r.wall_s;
  out.exit_status = r.exit_status;
  if (!r.error.empty()) {
    out.error = r.error;
  } else if (r.timed_out) {
    out.error = "QEMU did not finish within " + std::to_string(o.timeout_s) + " s";
  } else if (r.exit_status != 0) {
    out.error = "QEMU exited with status " + std::to_string(r.exit_status) + ": " + out.console;
  }
  return out;
}

BoardRun run_on_host(const BoardInfo& board, const BoardRunOptions& o,
                     const std::vector<uint8_t>& sensor_bytes,
                     const std::vector<uint8_t>& host_bytes) {
  BoardRun out;
  const auto t0 = std::chrono::steady_clock::now();
  const HostScalar scalar =
      std::string(board.scalar) == "float" ? HostScalar::kFloat : HostScalar::kFixed32;
  HostBoardRun r =
      run_host_board(scalar, sensor_bytes, host_bytes, o.max_frames, o.heading_alignment);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.error = r.error;
  out.device_bytes = std::move(r.device_bytes);
  out.console = std::string(board.name) + ": input ended after " + std::to_string(r.frames_run) +
                " loop frames, overruns " + std::to_string(r.overruns) + "\n";
  return out;
}

}  // namespace

const std::vector<BoardInfo>& known_boards() {
  static const std::vector<BoardInfo> boards = {
      {"mps2-an386", BoardKind::kQemu, "mps2-an386", "float"},
      {"mps2-an385", BoardKind::kQemu, "mps2-an385", "fixed"},
      // The real MCU target's image, on QEMU's board with the same core (its USART driver runs;
      // QEMU has no model of its CAN and USB peripherals).
      {"stm32f405", BoardKind::kQemu, "netduinoplus2", "float"},
      {"host", BoardKind::kHost, "", "float"},
      {"host-fixed", BoardKind::kHost, "", "fixed"},
      {"linux", BoardKind::kLinux, "", "double"},
  };
  return boards;
}

const BoardInfo* find_board(const std::string& name) {
  for (const BoardInfo& b : known_boards()) {
    if (name == b.name) return &b;
  }
  return nullptr;
}

double board_rate_hz(const BoardInfo&) { return boards::kSuitRateHz; }

BoardRun run_board(const BoardInfo& board, const BoardRunOptions& options,
                   const std::vector<uint8_t>& sensor_bytes,
                   const std::vector<uint8_t>& host_bytes) {
  switch (board.kind) {
    case BoardKind::kQemu:
      return run_on_qemu(board, options, sensor_bytes, host_bytes);
    case BoardKind::kHost:
      return run_on_host(board, options, sensor_bytes, host_bytes);
    case BoardKind::kLinux:
      return run_on_linux(board, options, sensor_bytes, host_bytes);
  }
  BoardRun out;
  out.error = std::string("the ") + board.name + " board has no runner";
  return out;
}

std::string default_image_path(const std::string& build_dir, const BoardInfo& board) {
  if (board.kind == BoardKind::kLinux) {
    const std::string beside = sibling_program("suitkf-linux-board");
    return beside.empty() ? build_dir + "/bin/suitkf-linux-board" : beside;
  }
  return build_dir + "/mcu/board-" + board.name + "/suitkf-" + board.name + ".elf";
}

}  // namespace suitkf::simrun
