// suitkf calibrate: the functional calibration of a recording's hinges (knees, elbows) from the
// motion in it: each hinge's axis in both adjacent sensors' frames, whatever the mountings.
#include <cstdio>
#include <optional>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "suitkf/calibration/recording_calibration.hpp"
#include "suitkf/io/suit_recording.hpp"

namespace suitkf::cli {
namespace {

constexpr const char* kCalibrateUsage =
    "usage: suitkf calibrate REC.csv [--functional-frames A:B] [--min-excitation DEG]\n"
    "  REC is a suit recording (data/suit/README.md: time, then per sensor qw..qz, gyro, acc)\n"
    "  --functional-frames A:B  the rows of the functional motion (bend each knee and elbow),\n"
    "                           0-based, B exclusive (default: the whole recording)\n"
    "  --min-excitation DEG     the least circular standard deviation of a hinge's angle that\n"
    "                           determines its axis (default 5)\n"
    "Prints per hinge its axis in the parent's and the child's sensor frame, the uncertainty,\n"
    "and the hinge constraint error with the table's axis in the raw sensor frames and with the\n"
    "fitted axes. A hinge the motion did not bend enough is refused, with the reason.\n"
    "Not yet: the static pose for the mountings, a calibration file, the device (issue 15).\n";

int usage_error(const std::string& message) {
  std::fprintf(stderr, "suitkf calibrate: %s\n", message.c_str());
  return 2;
}

// "A:B" with 0 <= A < B, whole numbers.
bool parse_range(const std::string& text, int* first, int* end) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos) return false;
  double a = 0, b = 0;
  std::string error;
  if (!Args::to_double("--functional-frames", text.substr(0, colon), &a, &error) ||
      !Args::to_double("--functional-frames", text.substr(colon + 1), &b, &error))
    return false;
  if (!(a >= 0 && b > a && b <= 1e9) || a != double(int(a)) || b != double(int(b))) return false;
  *first = int(a);
  *end = int(b);
  return true;
}

}  // namespace

int run_calibrate(int argc, char** argv) {
  Args args(argc, argv);
  if (args.take_flag("--help") || args.take_flag("-h")) {
    std::fputs(kCalibrateUsage, stdout);
    return 0;
  }
  std::string error;
  std::optional<std::string> frames, min_excitation;
  if (!args.take_value("--functional-frames", &frames, &error) ||
      !args.take_value("--min-excitation", &min_excitation, &error))
    return usage_error(error);
  std::vector<std::string> positional;
  if (!args.positionals(&positional, &error)) return usage_error(error);
  if (positional.size() != 1) {
    std::fputs(kCalibrateUsage, stderr);
    return 2;
  }
  calibration::AxisFitSettings settings;
  if (min_excitation) {
    double value = 0;
    if (!Args::to_double("--min-excitation", *min_excitation, &value, &error))
      return usage_error(error);
    if (!(value >= 0)) return usage_error("--min-excitation must be >= 0");
    settings.min_excitation_deg = value;
  }
  int first = 0, end = 0;
  if (frames && !parse_range(*frames, &first, &end))
    return usage_error("--functional-frames takes A:B with 0 <= A < B");

  io::SuitRecording recording;
  io::LoadError load_error;
  if (!io::load_suit_recording(positional[0], &recording, &load_error)) {
    std::fprintf(stderr, "suitkf calibrate: %s:%d: %s\n", positional[0].c_str(), load_error.line,
                 load_error.message.c_str());
    return 2;
  }
  if (frames && end > recording.row_count())
    return usage_error("--functional-frames ends after the recording's " +
                       std::to_string(recording.row_count()) + " rows");
  const auto hinges =
      calibration::calibrate_recording_hinges(recording, first, frames ? end - first : 0, settings);
  if (hinges.empty()) {
    std::fprintf(stderr,
                 "suitkf calibrate: %s: no hinge of the suit has a recorded sensor on both sides\n",
                 positional[0].c_str());
    return 1;
  }
  std::printf("%s: %d rows, %d hinges between recorded sensors\n", positional[0].c_str(),
              frames ? end - first : recording.row_count(), int(hinges.size()));
  std::fputs(calibration::describe_recorded_hinges(hinges).c_str(), stdout);
  for (const auto& h : hinges)
    if (h.fit.outcome != calibration::AxisFitOutcome::kFitted) return 1;
  return 0;
}

}  // namespace suitkf::cli
