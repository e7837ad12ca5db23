// suitkf bench heading: long captures with sensor heading errors through `suitkf sim`, against
// the same capture without them and the loop without its heading alignment (issue 17;
// docs/results.md, "Heading errors").
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "args.hpp"
#include "suitkf/simrun/heading_bench.hpp"

namespace suitkf::cli {
namespace {

constexpr const char* kUsage =
    "usage: suitkf bench heading [--json] [--clips A.bvh,B.bvh...] [--board B] [--seconds S]\n"
    "                            [--window-s W] [--seed N] [--orientation-only] [--data DIR]\n"
    "  default: DIR/mocap/cmu/02_01.bvh (a walk) and 05_01.bvh (a dance; DIR: the repository's\n"
    "  data/), each played forward and back for 600 s on board host, windows of 60 s, with the\n"
    "  gyro, 2 deg noise, seed 1; heading walk 0.3 deg/sqrt(s), offsets within +-30 deg, 30 deg\n"
    "  for 10 s on LeftLowerLeg and RightForeArm at half the capture\n";

void say(const std::string& what) { std::fprintf(stderr, "  %s\n", what.c_str()); }

int usage_error(const std::string& error) {
  std::fprintf(stderr, "suitkf bench heading: %s\n%s", error.c_str(), kUsage);
  return 2;
}

}  // namespace

int run_bench_heading(int argc, char** argv) {
  Args args(argc, argv);
  std::string error;
  std::optional<std::string> clips, board, seconds, window, seed, data_dir;
  if (!args.take_value("--clips", &clips, &error) || !args.take_value("--board", &board, &error) ||
      !args.take_value("--seconds", &seconds, &error) ||
      !args.take_value("--window-s", &window, &error) ||
      !args.take_value("--seed", &seed, &error) || !args.take_value("--data", &data_dir, &error))
    return usage_error(error);
  const bool json = args.take_flag("--json");
  const bool orientation_only = args.take_flag("--orientation-only");
  std::vector<std::string> rest;
  if (!args.positionals(&rest, &error) || !rest.empty())
    return usage_error(error.empty() ? "unexpected arguments" : error);
  simrun::HeadingBenchOptions o;
  const std::string data = data_dir.value_or(SUITKF_DATA_DIR);
  o.clips = clips ? Args::split_list(*clips)
                  : std::vector<std::string>{data + "/mocap/cmu/02_01.bvh",
                                             data + "/mocap/cmu/05_01.bvh"};
  if (o.clips.empty()) return usage_error("no clips");
  if (board) o.board = *board;
  o.gyro = !orientation_only;
  double v = 0;
  if (seconds) {
    if (!Args::to_double("--seconds", *seconds, &v, &error) || !(v >= 10) || v > 86400)
      return usage_error(error.empty() ? "--seconds wants a number in [10, 86400]" : error);
    o.seconds = v;
  }
  if (window) {
    if (!Args::to_double("--window-s", *window, &v, &error) || !(v >= 1) || v > o.seconds / 2)
      return usage_error(error.empty() ? "--window-s wants a number in [1, seconds / 2]" : error);
    o.window_s = v;
  } else {
    o.window_s = std::min(o.window_s, o.seconds / 4);
  }
  if (seed) {
    if (!Args::to_double("--seed", *seed, &v, &error) || v < 0 || v > 1e15 ||
        v != static_cast<double>(static_cast<uint64_t>(v)))
      return usage_error(error.empty() ? "--seed wants a whole number" : error);
    o.seed = static_cast<uint64_t>(v);
  }
  o.build_dir = SUITKF_BUILD_DIR;
  char work[] = "/tmp/suitkf-headbench-XXXXXX";  // short: the QEMU sockets' paths
  if (::mkdtemp(work) == nullptr) {
    std::fputs("suitkf bench heading: cannot create a work directory in /tmp\n", stderr);
    return 1;
  }
  o.work_dir = work;
  std::vector<simrun::HeadingCapture> captures;
  const bool ok = simrun::run_heading_bench(o, &captures, &error, say);
  std::error_code ec;
  std::filesystem::remove_all(work, ec);
  if (!ok) {
    std::fprintf(stderr, "suitkf bench heading: %s\n", error.c_str());
    return error.find("unknown board") != std::string::npos ? 2 : 1;
  }
  std::fputs(json ? simrun::heading_bench_json(o, captures).c_str()
                  : simrun::heading_bench_table(o, captures).c_str(),
             stdout);
  return 0;
}

}  // namespace suitkf::cli
