// suitkf bench accuracy: our filter against One Euro, SLERP smoothing and a zero-phase
// Butterworth, on the CMU clips with simulated sensor noise and on the real suit recording
// (docs/results.md, "Accuracy against the filters people use").
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "args.hpp"
#include "suitkf/evaluation/accuracy_bench.hpp"
#include "suitkf/evaluation/accuracy_report.hpp"
#include "suitkf/plot/svg_plot.hpp"

namespace suitkf::cli {

namespace {
constexpr const char* kUsage =
    "usage: suitkf bench accuracy [--json] [--quick] [--seed N] [--uncertainty-factor F]\n"
    "                             [--out DIR] [--data DIR]\n";

// `text`, all of it, as a whole number; false otherwise (signs and fractions included).
bool parse_whole(const std::string& text, uint64_t* out) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
  *out = std::strtoull(text.c_str(), nullptr, 10);
  return true;
}

// `text`, all of it, as a positive number; false otherwise.
bool parse_positive(const std::string& text, float* out) {
  char* end = nullptr;
  *out = std::strtof(text.c_str(), &end);
  return !text.empty() && *end == '\0' && *out > 0;
}
}  // namespace

int run_bench_accuracy(int argc, char** argv) {
  Args args(argc, argv);
  std::string error;
  std::optional<std::string> out_dir, data_dir, seed, factor;
  if (!args.take_value("--out", &out_dir, &error) ||
      !args.take_value("--data", &data_dir, &error) || !args.take_value("--seed", &seed, &error) ||
      !args.take_value("--uncertainty-factor", &factor, &error)) {
    std::fprintf(stderr, "suitkf bench accuracy: %s\n", error.c_str());
    return 2;
  }
  const bool json = args.take_flag("--json"), quick = args.take_flag("--quick");
  std::vector<std::string> rest;
  if (!args.positionals(&rest, &error) || !rest.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  evaluation::AccuracyOptions o;
  if (seed) {
    // The sensor noise's draw: the default 1 is what docs/results.md quotes; others show how much
    // the figures depend on it.
    if (!parse_whole(*seed, &o.seed)) {
      std::fprintf(stderr, "suitkf bench accuracy: --seed wants a whole number, not '%s'\n%s",
                   seed->c_str(), kUsage);
      return 2;
    }
  }
  if (factor) {
    // Ours' uncertainty in multiples of the sensor's variance (kNoiseUncertaintyFactor, 10, by
    // default): the scan of docs/results.md. The baselines' grids do not depend on it.
    if (!parse_positive(*factor, &o.uncertainty_factor)) {
      std::fprintf(stderr,
                   "suitkf bench accuracy: --uncertainty-factor wants a positive number, not "
                   "'%s'\n%s",
                   factor->c_str(), kUsage);
      return 2;
    }
  }
  o.data_dir = data_dir.value_or(SUITKF_DATA_DIR);
  o.quick = quick;
  evaluation::AccuracyReport report;
  if (!evaluation::run_accuracy(o, &report, &error)) {
    std::fprintf(stderr, "suitkf bench accuracy: %s\n", error.c_str());
    return error.find(".bvh") != std::string::npos || error.find(".csv") != std::string::npos ? 2
                                                                                              : 1;
  }
  const std::string dir = out_dir.value_or("build/figures");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = dir + "/accuracy_pareto.svg";
  const std::string svg = plot::render_svg_stack(evaluation::accuracy_plots(report), 900, 420);
  FILE* f = std::fopen(path.c_str(), "w");
  const bool written = f != nullptr && std::fwrite(svg.data(), 1, svg.size(), f) == svg.size();
  if (f != nullptr) std::fclose(f);
  if (!written) {
    std::fprintf(stderr, "suitkf bench accuracy: cannot write %s\n", path.c_str());
    return 1;
  }
  if (json) {
    evaluation::print_accuracy_json(report, stdout);
  } else {
    evaluation::print_accuracy_text(report, stdout);
    std::printf("plot: %s\n", path.c_str());
  }
  return 0;
}

}  // namespace suitkf::cli
