// suitkf bench: benchmarks that print their figures (and JSON with --json).
#include <cstdio>
#include <cstring>

#include "commands.hpp"
#include "suitkf/bench/bench_estimator.hpp"

namespace suitkf::cli {

int run_bench_accuracy(int argc, char** argv);  // cmd_bench_accuracy.cpp

int run_bench(int argc, char** argv) {
  if (argc >= 1 && std::strcmp(argv[0], "estimator") == 0)
    return bench::run_bench_estimator(argc - 1, argv + 1, stdout);
  if (argc >= 1 && std::strcmp(argv[0], "accuracy") == 0)
    return run_bench_accuracy(argc - 1, argv + 1);
  if (argc >= 1 && std::strcmp(argv[0], "firmware") == 0)
    return run_bench_firmware(argc - 1, argv + 1);
  std::fputs(
      "usage: suitkf bench estimator [--json] [--frames N]\n"
      "       suitkf bench accuracy [--json] [--quick] [--out DIR] [--data DIR]\n"
      "       suitkf bench firmware [--json] [--frames N] [--warmup W] [--first-row R] "
      "[--no-build]\n",
      stderr);
  return 2;
}

}  // namespace suitkf::cli
