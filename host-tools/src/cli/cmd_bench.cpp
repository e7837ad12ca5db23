// suitkf bench: benchmarks that print their figures (and JSON with --json).
#include <cstdio>
#include <cstring>

#include "commands.hpp"
#include "suitkf/bench/bench_estimator.hpp"

namespace suitkf::cli {

int run_bench_accuracy(int argc, char** argv);  // cmd_bench_accuracy.cpp
int run_bench_soak(int argc, char** argv);      // cmd_bench_soak.cpp
int run_bench_device(int argc, char** argv);    // cmd_bench_device.cpp
int run_bench_heading(int argc, char** argv);   // cmd_bench_heading.cpp

int run_bench(int argc, char** argv) {
  if (argc >= 1 && std::strcmp(argv[0], "estimator") == 0)
    return bench::run_bench_estimator(argc - 1, argv + 1, stdout);
  if (argc >= 1 && std::strcmp(argv[0], "accuracy") == 0)
    return run_bench_accuracy(argc - 1, argv + 1);
  if (argc >= 1 && std::strcmp(argv[0], "firmware") == 0)
    return run_bench_firmware(argc - 1, argv + 1);
#ifdef SUITKF_HAVE_BENCH_LOGGING
  if (argc >= 1 && std::strcmp(argv[0], "logging") == 0)
    return run_bench_logging(argc - 1, argv + 1);
  if (argc >= 1 && std::strcmp(argv[0], "device") == 0) return run_bench_device(argc - 1, argv + 1);
  if (argc >= 1 && std::strcmp(argv[0], "heading") == 0)
    return run_bench_heading(argc - 1, argv + 1);
#endif
#ifdef SUITKF_HAVE_SOAK
  if (argc >= 1 && std::strcmp(argv[0], "soak") == 0) return run_bench_soak(argc - 1, argv + 1);
#endif
  std::fputs(
      "usage: suitkf bench estimator [--json] [--frames N]\n"
      "       suitkf bench accuracy [--json] [--quick] [--seed N] [--uncertainty-factor F]\n"
      "                             [--out DIR] [--data DIR]\n"
      "       suitkf bench firmware [--json] [--frames N] [--warmup W] [--first-row R] "
      "[--no-build]\n"
      "       suitkf bench soak [--hours H | --seconds S] [--rate HZ] [--seed N] [--json]\n"
      "       suitkf bench logging [--suits N] [--seconds S] [--rate HZ] [--json]\n"
      "       suitkf bench device [--json] [--boards B,B...] [--clips A.bvh,...] [--noise-deg D]\n"
      "                           [--seed N] [--data DIR]\n"
      "       suitkf bench heading [--json] [--clips A.bvh,...] [--board B] [--seconds S]\n"
      "                            [--window-s W] [--seed N] [--orientation-only] [--data DIR]\n",
      stderr);
  return 2;
}

}  // namespace suitkf::cli
