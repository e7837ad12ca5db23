// suitkf: the host command line. One binary, one subcommand per job.
#include <cstdio>
#include <cstring>

#include "commands.hpp"

namespace {

constexpr const char* kUsage =
    "usage: suitkf <command> [options]\n"
    "commands:\n"
    "  edit IN.bvh -o OUT.bvh [--uncertainty U] [--process-noise Q] [--report]\n"
    "                          filter a BVH clip with the hierarchical Kalman filter\n"
    "  calibrate REC.csv [--pose-frames A:B] [-o CAL]\n"
    "                          a wearer's calibration from a recording of any suit\n"
    "  calibrate --device SPEC [--pose n|t] [-o CAL]\n"
    "                          calibrate the wearer of a live suit, guided on the terminal\n"
    "  figures [--out DIR] [--json]\n"
    "                          the paper's figures 4-6 (SVG) and the constraint figures\n"
    "  bench estimator [--json] [--frames N]\n"
    "                          measure the estimator against dense and monolithic baselines\n"
    "  bench accuracy [--json] [--quick] [--seed N] [--out DIR]\n"
    "                          our filter against One Euro, SLERP and Butterworth on real clips\n"
    "  bench firmware [--json] [--frames N]\n"
    "                          instructions per frame of the firmware filter, counted in QEMU\n"
    "  bench soak [--hours H] [--rate HZ] [--seed N] [--json]\n"
    "                          the boards' loop for a simulated hour with random faults\n"
    "  log -o LOG [--device SPEC]...\n"
    "                          stream controllers into a crash-safe log\n"
    "  export LOG -o OUT.bvh|OUT.csv\n"
    "                          a suitkf log as BVH or CSV\n"
    "  inspect LOG             records, corruption and missed frames of a suitkf log\n"
    "  view [LOG | --live DEVICE] [--port N]\n"
    "                          a 3D view of the suit in the browser\n"
    "  sim CLIP.bvh --report R.json --out OUT.bvh [--board B] [--sensor-model F]\n"
    "                          the simulated suit into the real firmware (QEMU), with figures\n"
    "  flash --board stm32f405 [--via openocd|dfu-util|st-flash] [--dry-run] [--image FILE]\n"
    "                          check a board image and put it on the chip\n"
    "run 'suitkf <command> --help' for a command's options\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const char* command = argv[1];
  if (std::strcmp(command, "edit") == 0) return suitkf::cli::run_edit(argc - 2, argv + 2);
  if (std::strcmp(command, "calibrate") == 0) return suitkf::cli::run_calibrate(argc - 2, argv + 2);
  if (std::strcmp(command, "bench") == 0) return suitkf::cli::run_bench(argc - 2, argv + 2);
  if (std::strcmp(command, "figures") == 0) return suitkf::cli::run_figures(argc - 2, argv + 2);
#ifdef SUITKF_HAVE_LOGGER
  if (std::strcmp(command, "log") == 0) return suitkf::cli::run_log(argc - 2, argv + 2);
  if (std::strcmp(command, "sim") == 0) return suitkf::cli::run_sim(argc - 2, argv + 2);
#endif
  if (std::strcmp(command, "export") == 0) return suitkf::cli::run_export(argc - 2, argv + 2);
  if (std::strcmp(command, "inspect") == 0) return suitkf::cli::run_inspect(argc - 2, argv + 2);
  if (std::strcmp(command, "view") == 0) return suitkf::cli::run_view(argc - 2, argv + 2);
  if (std::strcmp(command, "flash") == 0) return suitkf::cli::run_flash(argc - 2, argv + 2);
  std::fprintf(stderr, "suitkf: unknown command '%s'\n%s", command, kUsage);
  return 2;
}
