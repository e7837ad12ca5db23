// suitkf bench soak [--hours H | --seconds S] [--rate HZ] [--seed N] [--mean-gap S] [--log PATH]
//                   [--no-constraints] [--json] [--progress]
// The boards' device loop in simulated time with seeded random faults, logged as `suitkf log`
// logs it (host-tools/src/soak). Exit 0 when every frame the device produced is in the log or
// counted missing and the losses are exactly the ones injected on the link, 1 otherwise.
#include <cstdio>

#include "args.hpp"
#include "suitkf/soak/soak_run.hpp"

namespace suitkf::cli {

int run_bench_soak(int argc, char** argv) {
  Args args(argc, argv);
  std::string error;
  std::optional<std::string> hours, seconds, rate, seed, gap, log_path;
  soak::SoakOptions o;
  const bool json = args.take_flag("--json");
  o.progress = args.take_flag("--progress");
  o.constraints = !args.take_flag("--no-constraints");
  std::vector<std::string> rest;
  double v = 0;
  bool ok = args.take_value("--hours", &hours, &error) &&
            args.take_value("--seconds", &seconds, &error) &&
            args.take_value("--rate", &rate, &error) && args.take_value("--seed", &seed, &error) &&
            args.take_value("--mean-gap", &gap, &error) &&
            args.take_value("--log", &log_path, &error) && args.positionals(&rest, &error);
  if (ok && !rest.empty()) {
    error = "unexpected argument " + rest[0];
    ok = false;
  }
  if (ok && hours) ok = Args::to_double("--hours", *hours, &v, &error) && (o.seconds = v * 3600);
  if (ok && seconds) ok = Args::to_double("--seconds", *seconds, &v, &error) && (o.seconds = v);
  if (ok && rate) ok = Args::to_double("--rate", *rate, &v, &error) && (o.rate_hz = v);
  if (ok && seed) ok = Args::to_double("--seed", *seed, &v, &error) && (o.seed = v, true);
  if (ok && gap) ok = Args::to_double("--mean-gap", *gap, &v, &error) && (o.mean_gap_s = v);
  if (ok && (o.seconds < 10 || o.rate_hz < 60 || o.rate_hz > 1000 || o.mean_gap_s <= o.quiet_s)) {
    error = "need at least 10 s, a rate of 60..1000 Hz and a mean gap above 3 s";
    ok = false;
  }
  if (!ok) {
    std::fprintf(stderr,
                 "suitkf bench soak: %s\nusage: suitkf bench soak [--hours H | --seconds S] "
                 "[--rate HZ] [--seed N] [--mean-gap S] [--log PATH] [--no-constraints] [--json] "
                 "[--progress]\n",
                 error.c_str());
    return 2;
  }
  if (log_path) o.log_path = *log_path;
  const soak::SoakReport r = soak::run_soak(o);
  const std::string out = json ? soak::format_soak_json(r) : soak::format_soak_text(r);
  std::fputs(out.c_str(), stdout);
  return r.accounted() ? 0 : 1;
}

}  // namespace suitkf::cli
