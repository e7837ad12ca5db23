// The suitkf subcommands. Each returns the process exit code: 0 success, 1 runtime failure,
// 2 bad usage or malformed input (one line on stderr says which).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace suitkf::cli {

int run_edit(int argc, char** argv);
int run_calibrate(int argc, char** argv);  // cmd_calibrate.cpp
int run_calibrate_device(int argc, char** argv);  // --device: cmd_calibrate_device.cpp
int run_bench(int argc, char** argv);
int run_figures(int argc, char** argv);
int run_export(int argc, char** argv);
int run_inspect(int argc, char** argv);
int run_log(int argc, char** argv);
int run_view(int argc, char** argv);
int run_sim(int argc, char** argv);
int run_flash(int argc, char** argv);
int run_bench_firmware(int argc, char** argv);  // "bench firmware", cmd_bench_firmware.cpp
int run_bench_logging(int argc, char** argv);   // "bench logging", cmd_bench_logging.cpp

// MCU images, shared by `flash` and `bench firmware` (cmd_flash.cpp).
struct McuImageSize {
  uint32_t flash = 0;  // text + data (what the .bin holds), as cmake/mcu_size_report.cmake
  uint32_t ram = 0;    // data + bss + the stack reserve
};
// Sizes from an ELF image's section headers; false with *error set if it is not a 32-bit ELF.
bool read_mcu_image_size(const std::string& elf, McuImageSize* size, std::string* error);
// Configures (once) and builds a cross project in binary_dir with a toolchain file of
// cmake/toolchains and -Dcache_args; the tools' output goes to binary_dir/../NAME.log. false with
// *error naming the log if either step fails.
bool build_mcu_project(const std::string& source_dir, const std::string& binary_dir,
                       const std::string& toolchain, const std::vector<std::string>& cache_args,
                       std::string* error);
// Runs argv[0] (found on PATH) with its output appended to log_path ("" = inherited); returns
// its exit status, 127 if it could not be started.
int run_tool(const std::vector<std::string>& argv, const std::string& log_path);

}  // namespace suitkf::cli
