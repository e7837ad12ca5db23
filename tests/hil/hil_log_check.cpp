// hil_log_check LOG MIN_FRAMES: check_log (log_check.hpp) on one log, for the in-guest script.
// Prints the verdict; exit 0 if the log passes, 1 if not, 2 on bad usage.
#include <cstdio>
#include <cstdlib>

#include "log_check.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fputs("usage: hil_log_check LOG MIN_FRAMES\n", stderr);
    return 2;
  }
  const suitkf::hil::LogVerdict v = suitkf::hil::check_log(argv[1], std::strtoull(argv[2], 0, 10));
  std::printf("%s: %s: %s\n", argv[1], v.ok() ? "PASS" : "FAIL", v.summary().c_str());
  return v.ok() ? 0 : 1;
}
