// suitkf bench firmware [--json] [--frames N] [--warmup W] [--first-row R] [--no-build]
//                       [--data DIR]
//
// Instructions per 23-segment frame of the firmware's filter, counted in QEMU: the benchmark
// images of bench/firmware (our filter as the boards run it: float on the Cortex-M4F of
// mps2-an386, Fixed32 on the Cortex-M3 of mps2-an385; and the plain dense baseline of
// host-tools/src/bench, float on the M4F) step frames of the real suit recording under a TCG
// plugin that counts executed guest instructions (bench/firmware/plugin/insn_count.c). The M4F
// float image also runs without the gyro updates (quaternion + constraints) and without both.
//
// Each image runs twice on the same input: once stepping the filter and once only preparing the
// frames (an empty frame). Both first step W warm-up frames; the difference of the two counts,
// divided by N, is the filter step alone, per frame. The frame rate at 168 MHz assumes 1.3 cycles
// per instruction (QEMU is not cycle-accurate; an M4F with flash wait states and its
// ART accelerator runs about 1.1 to 1.5 on such code: an assumption, not a measurement).
//
// It also prints flash and RAM of the board images (mps2-an386, mps2-an385 and the stm32f405
// hardware image, built as `suitkf flash` builds it) and of the benchmark images. Everything is
// built in the build tree's mcu/ directory first (incrementally; --no-build uses what is there).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "suitkf/bench_fw/frame_blob.hpp"
#include "suitkf/boards/suit_definition.hpp"
#include "suitkf/io/gyro_alignment.hpp"
#include "suitkf/io/suit_recording.hpp"

namespace suitkf::cli {
namespace {

namespace fs = std::filesystem;

constexpr double kCpuHz = 168e6;
constexpr double kCyclesPerInstruction = 1.3;
constexpr double kGoalInsnsM4f = 60000;
constexpr uint32_t kGoalFlashStm32 = 128u * 1024u, kGoalRamStm32 = 48u * 1024u;
constexpr int kSegments = boards::kSuitSegments;

// The boards' suit (boards/common/include/suitkf/boards/suit_definition.hpp): BID 0 = no sensor.
bool suit_has_sensor(int segment) { return boards::kSuitSensorIds[segment] != 0; }

struct Build {
  const char* key;  // the JSON name
  const char* core;
  const char* scalar;
  const char* filter;
  const char* machine;
  std::string elf;
  std::vector<std::string> options;  // after WARMUP FRAMES on the image's command line
  uint64_t step = 0, empty = 0;
  double per_frame = 0;
};

// The recording's rows [first, first + count) as the images' blob, mapped onto the suit as the
// QEMU tests map it (tests/firmware/host_run/suit_stream.cpp): io::suit23_segment_for names each
// IMU's segment; segments without a suit sensor (L3, the lower-back IMU) are left out; the gyros
// are first rotated into the orientations' axes (io::fit_gyro_alignment).
bool write_blob(const std::string& csv, int first, int count, const std::string& out, int* sensors,
                std::string* error) {
  io::SuitRecording rec;
  io::LoadError err;
  if (!io::load_suit_recording(csv, &rec, &err)) {
    *error = csv + ":" + std::to_string(err.line) + ": " + err.message;
    return false;
  }
  io::apply_gyro_alignment(io::fit_gyro_alignment(rec), &rec);
  if (first < 0 || count <= 0 || first + count > rec.row_count()) {
    *error = csv + " has " + std::to_string(rec.row_count()) + " rows, fewer than " +
             std::to_string(first + count);
    return false;
  }
  if (sizeof(bench_fw::BlobHeader) + sizeof(bench_fw::BlobSample) * size_t(count) * kSegments >
      bench_fw::kBlobCapacity) {
    *error = "too many frames for the images' blob area";
    return false;
  }
  std::vector<int> segment(rec.segment_count(), -1);
  *sensors = 0;
  for (int s = 0; s < rec.segment_count(); ++s) {
    const int seg = io::suit23_segment_for(rec.segment_names[s]);
    if (seg >= 0 && seg < kSegments && suit_has_sensor(seg)) segment[s] = seg;
    *sensors += segment[s] >= 0;
  }
  std::vector<bench_fw::BlobSample> frame(kSegments);
  std::ofstream f(out, std::ios::binary);
  const bench_fw::BlobHeader h{bench_fw::kBlobMagic, bench_fw::kBlobVersion, uint32_t(count),
                               uint32_t(kSegments)};
  f.write(reinterpret_cast<const char*>(&h), sizeof h);
  for (int r = first; r < first + count; ++r) {
    for (auto& s : frame) s = bench_fw::BlobSample{};
    for (int s = 0; s < rec.segment_count(); ++s) {
      if (segment[s] < 0) continue;
      bench_fw::BlobSample& b = frame[segment[s]];
      const io::SuitRecording::Sample& in = rec.at(r, s);
      b.flags = bench_fw::kSampleOrientation | bench_fw::kSampleRate;
      for (int k = 0; k < 4; ++k) b.q_wxyz[k] = static_cast<float>(in.q_wxyz[k]);
      for (int k = 0; k < 3; ++k) b.rate_rad_s[k] = static_cast<float>(in.gyr_rad_s[k]);
    }
    f.write(reinterpret_cast<const char*>(frame.data()),
            std::streamsize(sizeof(bench_fw::BlobSample) * frame.size()));
  }
  if (!f) {
    *error = "cannot write " + out;
    return false;
  }
  return true;
}

// One QEMU run of an image; the plugin's count in *insns.
bool count_run(const Build& b, const std::string& mode, int warmup, int frames,
               const std::string& blob, const std::string& work, uint64_t* insns,
               std::string* error) {
  const std::string tag = std::string(b.key) + "-" + mode;
  const std::string count_file = work + "/" + tag + ".count", log = work + "/" + tag + ".log";
  std::remove(count_file.c_str());
  std::remove(log.c_str());
  std::string semihosting = "enable=on,target=native,arg=bench,arg=" + mode +
                            ",arg=" + std::to_string(warmup) + ",arg=" + std::to_string(frames);
  for (const auto& o : b.options) semihosting += ",arg=" + o;
  const std::vector<std::string> cmd = {
      "timeout",
      "300",
      "qemu-system-arm",
      "-M",
      b.machine,
      "-display",
      "none",
      "-monitor",
      "none",
      "-nodefaults",
      "-net",
      "none",
      "-semihosting-config",
      semihosting,
      "-device",
      "loader,file=" + blob + ",addr=" + std::to_string(bench_fw::kBlobAddress) + ",force-raw=on",
      "-plugin",
      std::string(SUITKF_INSN_PLUGIN) + ",out=" + count_file,
      "-kernel",
      b.elf};
  const int rc = run_tool(cmd, log);
  if (rc != 0) {
    *error = tag + ": QEMU exited with status " + std::to_string(rc) + " (see " + log + ")";
    return false;
  }
  std::ifstream f(count_file);
  std::string word;
  unsigned long long n = 0;
  if (!(f >> word >> n) || word != "insns") {
    *error = tag + ": the plugin wrote no count to " + count_file;
    return false;
  }
  *insns = n;
  return true;
}

std::string grouped(double v) {
  std::string s = std::to_string(static_cast<long long>(std::llround(v)));
  for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(size_t(i), " ");
  return s;
}

struct ImageSize {
  std::string name;
  McuImageSize size;
};

constexpr const char* kUsage =
    "usage: suitkf bench firmware [--json] [--frames N] [--warmup W] [--first-row R] "
    "[--no-build] [--data DIR]\n";

}  // namespace

int run_bench_firmware(int argc, char** argv) {
  Args args(argc, argv);
  std::string error;
  std::optional<std::string> frames_s, warmup_s, first_s, data_dir;
  if (!args.take_value("--frames", &frames_s, &error) ||
      !args.take_value("--warmup", &warmup_s, &error) ||
      !args.take_value("--first-row", &first_s, &error) ||
      !args.take_value("--data", &data_dir, &error)) {
    std::fprintf(stderr, "suitkf bench firmware: %s\n%s", error.c_str(), kUsage);
    return 2;
  }
  const bool json = args.take_flag("--json"), no_build = args.take_flag("--no-build");
  std::vector<std::string> rest;
  if (!args.positionals(&rest, &error) || !rest.empty()) {
    std::fprintf(stderr, "suitkf bench firmware: %s\n%s",
                 error.empty() ? "extra arguments" : error.c_str(), kUsage);
    return 2;
  }
  double frames_d = 200, warmup_d = 20, first_d = 1000;
  if ((frames_s && !Args::to_double("--frames", *frames_s, &frames_d, &error)) ||
      (warmup_s && !Args::to_double("--warmup", *warmup_s, &warmup_d, &error)) ||
      (first_s && !Args::to_double("--first-row", *first_s, &first_d, &error)) || frames_d < 1 ||
      warmup_d < 1 || first_d < 0 || frames_d > 5000 || warmup_d > 5000) {
    std::fprintf(
        stderr, "suitkf bench firmware: %s\n%s",
        error.empty() ? "--frames and --warmup: 1..5000, --first-row: 0 or more" : error.c_str(),
        kUsage);
    return 2;
  }
  const int frames = int(frames_d), warmup = int(warmup_d), first = int(first_d);

  const std::string src = SUITKF_SOURCE_DIR, mcu = SUITKF_MCU_BUILD_DIR;
  const std::string tc = src + "/cmake/toolchains/";
  struct Project {
    std::string source, dir, toolchain;
    std::vector<std::string> cache;
  };
  const std::vector<Project> projects = {
      {src + "/bench/firmware", mcu + "/bench-cortex-m4f", tc + "cortex-m4f.cmake", {}},
      {src + "/bench/firmware", mcu + "/bench-cortex-m3", tc + "cortex-m3.cmake", {}},
      // The board images: the QEMU tests' trees (tests/firmware/qemu_tests.cmake), and the
      // stm32f405 hardware image as `suitkf flash` builds it.
      {src + "/boards",
       mcu + "/board-mps2-an386",
       tc + "cortex-m4f.cmake",
       {"SUITKF_BOARD=mps2-an386"}},
      {src + "/boards",
       mcu + "/board-mps2-an385",
       tc + "cortex-m3.cmake",
       {"SUITKF_BOARD=mps2-an385"}},
      {src + "/boards",
       mcu + "/board-stm32f405-hw",
       tc + "cortex-m4f.cmake",
       {"SUITKF_BOARD=stm32f405", "SUITKF_SEMIHOSTING=OFF"}},
  };
  if (!no_build) {
    for (const Project& p : projects) {
      if (!json) std::fprintf(stderr, "building %s\n", p.dir.c_str());
      if (!build_mcu_project(p.source, p.dir, p.toolchain, p.cache, &error)) {
        std::fprintf(stderr, "suitkf bench firmware: %s\n", error.c_str());
        return 1;
      }
    }
  }

  const std::string work = mcu + "/bench-run";
  std::error_code ec;
  fs::create_directories(work, ec);
  const std::string csv = data_dir.value_or(SUITKF_DATA_DIR) + "/suit/qmt_fullbody_16imu_100hz.csv";
  const std::string blob = work + "/frames.bin";
  int sensors = 0;
  if (!write_blob(csv, first, warmup + frames, blob, &sensors, &error)) {
    std::fprintf(stderr, "suitkf bench firmware: %s\n", error.c_str());
    return error.find(".csv") != std::string::npos ? 2 : 1;
  }

  std::vector<Build> builds = {
      {"mps2-an386",
       "Cortex-M4F",
       "float",
       "ours: gyro, joint constraints",
       "mps2-an386",
       mcu + "/bench-cortex-m4f/suitkf-bench-float.elf",
       {}},
      {"mps2-an385",
       "Cortex-M3",
       "Fixed32",
       "ours: gyro, joint constraints",
       "mps2-an385",
       mcu + "/bench-cortex-m3/suitkf-bench-fixed.elf",
       {}},
      {"dense_baseline",
       "Cortex-M4F",
       "float",
       "dense: quaternion only, no constraints",
       "mps2-an386",
       mcu + "/bench-cortex-m4f/suitkf-bench-dense.elf",
       {}},
      {"mps2-an386_quat_only",
       "Cortex-M4F",
       "float",
       "ours: quaternion only, no constraints",
       "mps2-an386",
       mcu + "/bench-cortex-m4f/suitkf-bench-float.elf",
       {"quat-only", "no-constraints"}},
      // What the heading alignment (an experiment, off on the boards) would cost.
      {"mps2-an386_heading",
       "Cortex-M4F",
       "float",
       "ours: gyro, constraints, heading",
       "mps2-an386",
       mcu + "/bench-cortex-m4f/suitkf-bench-float.elf",
       {"heading"}},
      // The goal's "with constraints" without the gyro updates.
      {"mps2-an386_quat_constraints",
       "Cortex-M4F",
       "float",
       "ours: quaternion, joint constraints",
       "mps2-an386",
       mcu + "/bench-cortex-m4f/suitkf-bench-float.elf",
       {"quat-only"}},
  };
  // Indices of the builds the goals and ratios name.
  constexpr size_t kGyroConstraints = 0, kFixedM3 = 1, kDense = 2, kQuatConstraints = 5;
  for (Build& b : builds) {
    if (!count_run(b, "step", warmup, frames, blob, work, &b.step, &error) ||
        !count_run(b, "empty", warmup, frames, blob, work, &b.empty, &error)) {
      std::fprintf(stderr, "suitkf bench firmware: %s\n", error.c_str());
      return 1;
    }
    if (b.step <= b.empty) {
      std::fprintf(stderr,
                   "suitkf bench firmware: %s: the step run (%llu) is not above the "
                   "empty run (%llu)\n",
                   b.key, (unsigned long long)b.step, (unsigned long long)b.empty);
      return 1;
    }
    b.per_frame = double(b.step - b.empty) / frames;
  }

  std::vector<ImageSize> images;
  const std::vector<std::pair<std::string, std::string>> elfs = {
      {"mps2-an386 (board, QEMU test image)", mcu + "/board-mps2-an386/suitkf-mps2-an386.elf"},
      {"mps2-an385 (board, QEMU test image)", mcu + "/board-mps2-an385/suitkf-mps2-an385.elf"},
      {"stm32f405 (board, hardware image)", mcu + "/board-stm32f405-hw/suitkf-stm32f405.elf"},
      {"bench float (M4F)", mcu + "/bench-cortex-m4f/suitkf-bench-float.elf"},
      {"bench dense (M4F)", mcu + "/bench-cortex-m4f/suitkf-bench-dense.elf"},
      {"bench fixed (M3)", mcu + "/bench-cortex-m3/suitkf-bench-fixed.elf"},
  };
  for (const auto& [name, elf] : elfs) {
    ImageSize s{name, {}};
    if (!read_mcu_image_size(elf, &s.size, &error)) {
      std::fprintf(stderr, "suitkf bench firmware: %s\n", error.c_str());
      return 1;
    }
    images.push_back(s);
  }
  const McuImageSize stm32 = images[2].size;
  const auto rate = [](double insns) { return kCpuHz / (insns * kCyclesPerInstruction); };

  if (json) {
    std::printf(
        "{\"recording\": \"data/suit/qmt_fullbody_16imu_100hz.csv\", \"first_measured_row\": %d, "
        "\"warmup_frames\": %d, \"frames\": %d, \"segments\": %d, \"sensors\": %d,\n"
        " \"method\": \"(instructions with the filter step - instructions of empty "
        "frames) / frames, QEMU TCG plugin\", \"cpu_hz\": %.0f, "
        "\"cycles_per_instruction_assumed\": %.1f,\n \"builds\": {\n",
        first + warmup, warmup, frames, kSegments, sensors, kCpuHz, kCyclesPerInstruction);
    for (size_t i = 0; i < builds.size(); ++i) {
      const Build& b = builds[i];
      std::printf(
          "  \"%s\": {\"core\": \"%s\", \"scalar\": \"%s\", \"filter\": \"%s\", "
          "\"instructions_per_frame\": %lld, \"instructions_step_run\": %llu, "
          "\"instructions_empty_run\": %llu, \"frame_rate_hz_at_168mhz\": %.0f}%s\n",
          b.key, b.core, b.scalar, b.filter, std::llround(b.per_frame), (unsigned long long)b.step,
          (unsigned long long)b.empty, rate(b.per_frame), i + 1 < builds.size() ? "," : "");
    }
    std::printf(" },\n \"images\": {\n");
    for (size_t i = 0; i < images.size(); ++i) {
      std::printf("  \"%s\": {\"flash_bytes\": %u, \"ram_bytes\": %u}%s\n", images[i].name.c_str(),
                  images[i].size.flash, images[i].size.ram, i + 1 < images.size() ? "," : "");
    }
    std::printf(
        " },\n \"ratios\": {\"dense_over_gyro_constraints\": %.2f, "
        "\"fixed_m3_over_float_m4f\": %.2f},\n",
        builds[kDense].per_frame / builds[kGyroConstraints].per_frame,
        builds[kFixedM3].per_frame / builds[kGyroConstraints].per_frame);
    std::printf(
        " \"goals\": {\"m4f_instructions_per_frame_at_most\": %.0f, "
        "\"m4f_met\": %s, \"m4f_quaternion_constraints_met\": %s, "
        "\"stm32f405_flash_at_most\": %u, \"stm32f405_ram_at_most\": "
        "%u, \"stm32f405_flash_met\": %s, \"stm32f405_ram_met\": %s}\n}\n",
        kGoalInsnsM4f, builds[kGyroConstraints].per_frame <= kGoalInsnsM4f ? "true" : "false",
        builds[kQuatConstraints].per_frame <= kGoalInsnsM4f ? "true" : "false", kGoalFlashStm32,
        kGoalRamStm32, stm32.flash <= kGoalFlashStm32 ? "true" : "false",
        stm32.ram <= kGoalRamStm32 ? "true" : "false");
    return 0;
  }

  std::printf(
      "Instructions per 23-segment frame (%d sensed segments), counted in QEMU with a TCG "
      "plugin:\nrows %d..%d of data/suit after %d warm-up frames; (step run - empty-frame "
      "run) / %d frames.\nFrame rate: %.0f MHz / (instructions x %.1f cycles per "
      "instruction, assumed).\n\n",
      sensors, first + warmup, first + warmup + frames - 1, warmup, frames, kCpuHz / 1e6,
      kCyclesPerInstruction);
  std::printf("%-28s %-11s %-8s %-38s %14s %16s\n", "build", "core", "scalar", "filter",
              "instr/frame", "frames/s @168MHz");
  for (const Build& b : builds) {
    std::printf("%-28s %-11s %-8s %-38s %14s %16.0f\n", b.key, b.core, b.scalar, b.filter,
                grouped(b.per_frame).c_str(), rate(b.per_frame));
  }
  std::printf("\n%-40s %12s %12s\n", "image", "flash (B)", "RAM (B)");
  for (const ImageSize& s : images) {
    std::printf("%-40s %12u %12u\n", s.name.c_str(), s.size.flash, s.size.ram);
  }
  std::printf(
      "\nRatios: dense baseline / ours (gyro + constraints) %.2f; M3 Fixed32 / M4F float %.2f.\n",
      builds[kDense].per_frame / builds[kGyroConstraints].per_frame,
      builds[kFixedM3].per_frame / builds[kGyroConstraints].per_frame);
  const auto met = [](double insns) { return insns <= kGoalInsnsM4f ? "met" : "not met"; };
  std::printf(
      "\nGoals: M4F with constraints at most %s instructions per frame: gyro + constraints %s "
      "(%s), quaternion + constraints %s (%s);\n"
      "       stm32f405 at most 128 KiB flash: %s (%u), at most 48 KiB RAM: %s (%u).\n",
      grouped(kGoalInsnsM4f).c_str(), met(builds[kGyroConstraints].per_frame),
      grouped(builds[kGyroConstraints].per_frame).c_str(), met(builds[kQuatConstraints].per_frame),
      grouped(builds[kQuatConstraints].per_frame).c_str(),
      stm32.flash <= kGoalFlashStm32 ? "met" : "not met", stm32.flash,
      stm32.ram <= kGoalRamStm32 ? "met" : "not met", stm32.ram);
  return 0;
}

}  // namespace suitkf::cli
