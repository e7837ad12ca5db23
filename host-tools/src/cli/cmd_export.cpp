// suitkf export / suitkf inspect: a suitkf log as BVH or CSV, and what a log holds.
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "suitkf/calibration/suit_calibration.hpp"
#include "suitkf/firmware/calibration_record.hpp"
#include "suitkf/log/log_export.hpp"
#include "suitkf/log/log_reader.hpp"

namespace suitkf::cli {
namespace {

constexpr const char* kExportUsage =
    "usage: suitkf export LOG -o OUT.bvh|OUT.csv [options]\n"
    "  --source N        which suit of a multi-suit log (default 0)\n"
    "  --suit NAME       skeleton to use when the log has no device hello: suit23 or cmu31\n"
    "  --frame-time S    BVH frame time in seconds (default: the device's nominal rate)\n"
    "  --calibration-out CAL  also write the calibration the device reported last in the\n"
    "                    log (firmware 0.4 reports it after Start and every change), for\n"
    "                    suitkf edit OUT.bvh --calibration CAL: the wearer's joint axes\n"
    "BVH fills frames the host missed with the last received pose, so frame numbers and\n"
    "timing match the device; CSV has one row per received frame.\n";

constexpr const char* kInspectUsage =
    "usage: suitkf inspect LOG\n"
    "  prints what a log holds: records recovered, corrupt or torn ones, and per suit the\n"
    "  frames received, the sequence gaps (frames the device sent that the host missed) and\n"
    "  the calibration records the device reported\n";

int fail(const char* command, const std::string& message, int code) {
  std::fprintf(stderr, "suitkf %s: %s\n", command, message.c_str());
  return code;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void print_recovery(const log::ReadReport& r) {
  std::printf("records: %zu recovered, %zu corrupt, %zu bytes skipped, %zu bytes torn at the end\n",
              r.records, r.corrupt_records, r.skipped_bytes, r.torn_tail_bytes);
}

// The last calibration the device reported in `stream`, checked against the suit's topology;
// false with the reason.
bool last_calibration(const log::PoseStream& stream, uint32_t topology_hash,
                      firmware::CalibrationRecord* record, std::string* error) {
  if (stream.calibrations.empty()) {
    *error =
        "the log holds no calibration report (firmware before 0.4, or the suit never "
        "streamed)";
    return false;
  }
  const std::vector<uint8_t>& bytes = stream.calibrations.back();
  const firmware::RecordStatus st = firmware::decode_calibration(
      protocol::ConstByteSpan(bytes.data(), bytes.size()), topology_hash, record);
  if (st != firmware::RecordStatus::kOk) {
    *error = std::string("the log's last calibration report: ") + firmware::to_string(st);
    return false;
  }
  return true;
}

}  // namespace

int run_export(int argc, char** argv) {
  Args args(argc, argv);
  if (args.take_flag("--help")) {
    std::fputs(kExportUsage, stdout);
    return 0;
  }
  std::string error;
  std::optional<std::string> out, source_text, suit_name, frame_time_text, calibration_out;
  if (!args.take_value("-o", &out, &error) || !args.take_value("--source", &source_text, &error) ||
      !args.take_value("--calibration-out", &calibration_out, &error) ||
      !args.take_value("--suit", &suit_name, &error) ||
      !args.take_value("--frame-time", &frame_time_text, &error)) {
    return fail("export", error, 2);
  }
  std::vector<std::string> positional;
  if (!args.positionals(&positional, &error)) return fail("export", error, 2);
  if (positional.size() != 1 || !out) return fail("export", "need LOG and -o OUT", 2);
  const bool bvh_out = ends_with(*out, ".bvh");
  if (!bvh_out && !ends_with(*out, ".csv")) {
    return fail("export", "output must end in .bvh or .csv: " + *out, 2);
  }
  double source = 0, frame_time = 0;
  if (source_text && (!Args::to_double("--source", *source_text, &source, &error) || source < 0 ||
                      source > 255 || source != static_cast<int>(source))) {
    return fail("export", error.empty() ? "--source must be 0..255" : error, 2);
  }
  if (frame_time_text && !Args::to_double("--frame-time", *frame_time_text, &frame_time, &error)) {
    return fail("export", error, 2);
  }

  const log::ReadResult read = log::read_log(positional[0]);
  if (!read.ok()) return fail("export", read.error, 2);
  const log::PoseStream stream =
      log::decode_pose_stream(read.records, static_cast<uint8_t>(source));
  if (stream.poses.empty()) return fail("export", "no pose frames from that suit in the log", 1);
  const log::KnownTopology* suit = nullptr;
  if (suit_name) {
    suit = log::find_topology(suit_name->c_str());
    if (suit == nullptr) return fail("export", "unknown suit '" + *suit_name + "'", 2);
  } else if (stream.has_hello) {
    suit = log::find_topology(stream.hello.topology_hash);
    if (suit == nullptr) {
      return fail("export",
                  "the device's suit (topology hash) is unknown to this host; name it with --suit",
                  1);
    }
  } else {
    return fail("export", "the log has no device hello: name the skeleton with --suit", 2);
  }

  if (calibration_out) {
    firmware::CalibrationRecord record;
    if (!last_calibration(stream, suit->hash, &record, &error) ||
        !calibration::write_calibration_file(*calibration_out, record, &error))
      return fail("export", error, 1);
  }
  std::string text;
  int filled = 0;
  if (bvh_out) {
    const log::BvhExport e = log::poses_to_bvh(stream, *suit, frame_time);
    text = bvh::write(e.clip);
    filled = e.filled_frames;
  } else {
    text = log::poses_to_csv(stream, *suit);
  }
  std::ofstream file(*out, std::ios::binary);
  if (!file || !(file << text) || !file.flush()) return fail("export", "cannot write " + *out, 1);
  std::printf("%s: %s; wrote %s", positional[0].c_str(), log::describe(stream).c_str(),
              out->c_str());
  if (filled > 0) std::printf(" (%d missed frames held)", filled);
  if (calibration_out)
    std::printf("; wrote the device's calibration to %s", calibration_out->c_str());
  std::printf("\n");
  return 0;
}

int run_inspect(int argc, char** argv) {
  Args args(argc, argv);
  if (args.take_flag("--help")) {
    std::fputs(kInspectUsage, stdout);
    return 0;
  }
  std::string error;
  std::vector<std::string> positional;
  if (!args.positionals(&positional, &error)) return fail("inspect", error, 2);
  if (positional.size() != 1) return fail("inspect", "need one LOG", 2);
  const log::ReadResult read = log::read_log(positional[0]);
  if (!read.ok()) return fail("inspect", read.error, 2);
  print_recovery(read.report);
  bool seen[256] = {};
  for (const log::Record& r : read.records) seen[r.source] = true;
  for (int s = 0; s < 256; ++s) {
    if (!seen[s]) continue;
    const log::PoseStream stream = log::decode_pose_stream(read.records, static_cast<uint8_t>(s));
    std::printf("suit %d: %s\n", s, log::describe(stream).c_str());
    for (const log::SequenceGap& g : stream.gaps) {
      std::printf("  missed frames %u..%u (%u)\n", g.first, g.first + g.count - 1, g.count);
    }
    if (!stream.calibrations.empty()) {
      const log::KnownTopology* suit =
          stream.has_hello ? log::find_topology(stream.hello.topology_hash) : nullptr;
      firmware::CalibrationRecord record;
      std::string why;
      const bool ok = suit != nullptr && last_calibration(stream, suit->hash, &record, &why);
      std::printf(
          "  calibration reports: %zu, the last %s\n", stream.calibrations.size(),
          ok ? "valid for the suit" : (suit == nullptr ? "for an unknown suit" : why.c_str()));
    }
  }
  return 0;
}

}  // namespace suitkf::cli
