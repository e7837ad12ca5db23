// suitkf bench logging: several simulated suits (real suitkf-linux-board processes) logged at once
// by one `suitkf log`, every frame accounted for, and the host CPU it took.
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <optional>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "suitkf/logbench/logging_bench.hpp"
#include "suitkf/simrun/subprocess.hpp"

namespace suitkf::cli {
namespace {

constexpr const char* kUsage =
    "usage: suitkf bench logging [--suits N] [--seconds S] [--rate HZ] [--json] [--keep DIR]\n"
    "                            [--board PROGRAM] [--priority P]\n"
    "  N suitkf-linux-board processes (default 8) at --rate (default 240 Hz, 23 segments), each\n"
    "  fed a CMU clip through the simulated suit's sensors, logged for S seconds (default 60) by\n"
    "  one `suitkf log`; then per suit the frames sent, logged and missed, and the CPU used.\n"
    "  --keep DIR keeps the log and the processes' output there; --priority P runs the boards'\n"
    "  loops SCHED_FIFO (a suit controller's setting). Exit 1 if a frame was lost.\n";

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "suitkf bench logging: %s\n", message.c_str());
  return code;
}

bool number(Args& args, const char* name, double lo, double hi, double* out, std::string* error) {
  std::optional<std::string> text;
  if (!args.take_value(name, &text, error)) return false;
  if (!text) return true;
  if (!Args::to_double(name, *text, out, error)) return false;
  if (!(*out >= lo && *out <= hi)) {
    *error = std::string("option ") + name + " must be in [" + std::to_string(lo) + ", " +
             std::to_string(hi) + "]";
    return false;
  }
  return true;
}

}  // namespace

int run_bench_logging(int argc, char** argv) {
  Args args(argc, argv);
  if (args.take_flag("--help")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  logbench::BenchOptions o;
  std::string error;
  double suits = o.suits, priority = 0;
  const bool json = args.take_flag("--json");
  std::optional<std::string> keep, board;
  if (!number(args, "--suits", 1, 64, &suits, &error) ||
      !number(args, "--seconds", 0.5, 86400, &o.seconds, &error) ||
      !number(args, "--rate", 60, 1000, &o.rate_hz, &error) ||
      !number(args, "--priority", 0, 99, &priority, &error) ||
      !args.take_value("--keep", &keep, &error) || !args.take_value("--board", &board, &error)) {
    return fail(error, 2);
  }
  std::vector<std::string> positional;
  if (!args.positionals(&positional, &error)) return fail(error, 2);
  if (!positional.empty()) return fail("unexpected argument '" + positional[0] + "'", 2);
  o.suits = static_cast<int>(suits);
  o.priority = static_cast<int>(priority);
  o.board_program = board ? *board : simrun::sibling_program("suitkf-linux-board");
  o.suitkf_program = simrun::sibling_program("suitkf");
  for (const char* c : {"02_01", "02_03", "02_04", "02_05", "02_06", "07_01"}) {
    o.clips.push_back(std::string(SUITKF_DATA_DIR) + "/mocap/cmu/" + c + ".bvh");
  }
  char work[] = "/tmp/suitkf-bench-logging-XXXXXX";
  if (keep) {
    o.work_dir = *keep;
    o.keep_files = true;
  } else if (::mkdtemp(work) != nullptr) {
    o.work_dir = work;
  } else {
    return fail("cannot create a work directory in /tmp", 1);
  }
  logbench::BenchResult r;
  const bool ok = logbench::run_logging_bench(o, &r, &error);
  if (!keep) ::rmdir(work);
  if (!ok) return fail(error, 1);
  std::fputs(json ? logbench::bench_json(o, r).c_str() : logbench::bench_table(o, r).c_str(),
             stdout);
  return r.every_frame_logged ? 0 : 1;
}

}  // namespace suitkf::cli
