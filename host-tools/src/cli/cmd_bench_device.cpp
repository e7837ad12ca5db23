// suitkf bench device: the boards' shipped defaults on the device path, every shipped clip through
// `suitkf sim` on each board, against the same loop at constraint weight 0 and the raw sensors
// (docs/results.md, "The device path").
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "args.hpp"
#include "suitkf/simrun/device_bench.hpp"

namespace suitkf::cli {
namespace {

constexpr const char* kUsage =
    "usage: suitkf bench device [--json] [--boards B,B...] [--clips A.bvh,B.bvh...] [--data DIR]\n"
    "                           [--noise-deg D] [--seed N] [--no-calibration]\n"
    "  default: every clip of DIR/mocap/cmu (DIR: the repository's data/), boards host and\n"
    "  mps2-an386 (the Cortex-M4F image in QEMU), 2 deg noise, seed 1; each row also with the\n"
    "  sensors mounted 20 deg off and suitkf sim --calibrate (--no-calibration: not)\n";

std::vector<std::string> shipped_clips(const std::string& data_dir) {
  std::vector<std::string> clips;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(data_dir + "/mocap/cmu", ec))
    if (e.path().extension() == ".bvh") clips.push_back(e.path().string());
  std::sort(clips.begin(), clips.end());
  return clips;
}

void say(const std::string& what) { std::fprintf(stderr, "  %s\n", what.c_str()); }

int usage_error(const std::string& error) {
  std::fprintf(stderr, "suitkf bench device: %s\n%s", error.c_str(), kUsage);
  return 2;
}

}  // namespace

int run_bench_device(int argc, char** argv) {
  Args args(argc, argv);
  std::string error;
  std::optional<std::string> boards, clips, data_dir, noise, seed;
  if (!args.take_value("--boards", &boards, &error) ||
      !args.take_value("--clips", &clips, &error) ||
      !args.take_value("--data", &data_dir, &error) ||
      !args.take_value("--noise-deg", &noise, &error) || !args.take_value("--seed", &seed, &error))
    return usage_error(error);
  const bool json = args.take_flag("--json");
  const bool no_calibration = args.take_flag("--no-calibration");
  std::vector<std::string> rest;
  if (!args.positionals(&rest, &error) || !rest.empty())
    return usage_error(error.empty() ? "unexpected arguments" : error);
  simrun::DeviceBenchOptions o;
  if (boards) o.boards = Args::split_list(*boards);
  o.calibration = !no_calibration;
  o.clips = clips ? Args::split_list(*clips) : shipped_clips(data_dir.value_or(SUITKF_DATA_DIR));
  if (o.clips.empty()) return usage_error("no clips");
  double v = 0;
  if (noise) {
    if (!Args::to_double("--noise-deg", *noise, &v, &error) || !(v > 0) || v > 45)
      return usage_error(error.empty() ? "--noise-deg wants a number in (0, 45]" : error);
    o.noise_deg = v;
  }
  if (seed) {
    if (!Args::to_double("--seed", *seed, &v, &error) || v < 0 || v != static_cast<uint64_t>(v))
      return usage_error(error.empty() ? "--seed wants a whole number" : error);
    o.seed = static_cast<uint64_t>(v);
  }
  o.build_dir = SUITKF_BUILD_DIR;
  char work[] = "/tmp/suitkf-devbench-XXXXXX";  // short: the QEMU sockets' paths
  if (::mkdtemp(work) == nullptr) {
    std::fputs("suitkf bench device: cannot create a work directory in /tmp\n", stderr);
    return 1;
  }
  o.work_dir = work;
  std::vector<simrun::DeviceRow> rows;
  const bool ok = simrun::run_device_bench(o, &rows, &error, say);
  std::error_code ec;
  std::filesystem::remove_all(work, ec);
  if (!ok) {
    std::fprintf(stderr, "suitkf bench device: %s\n", error.c_str());
    return error.find("unknown board") != std::string::npos ? 2 : 1;
  }
  std::fputs(json ? simrun::device_bench_json(o, rows).c_str()
                  : simrun::device_bench_table(o, rows).c_str(),
             stdout);
  return 0;
}

}  // namespace suitkf::cli
