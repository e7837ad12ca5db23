// suitkf sim: a mocap clip through the simulated suit's sensors into the real firmware (an MCU
// image in QEMU, or the boards' loop built for the host), its pose frames logged as `suitkf log`
// logs them, and a report against the clip's ground truth.
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "suitkf/log/known_topologies.hpp"
#include "suitkf/simrun/recording_input.hpp"
#include "suitkf/simrun/sim_plots.hpp"
#include "suitkf/simrun/sim_report.hpp"
#include "suitkf/simrun/simulation.hpp"

namespace suitkf::cli {
namespace {

constexpr const char* kSimUsage =
    "usage: suitkf sim CLIP.bvh|SUIT.csv --report REPORT.json --out OUT.bvh [options]\n"
    "  CLIP.bvh           a mocap clip (the CMU skeleton): its motion is the ground truth\n"
    "  SUIT.csv           the real suit recording (data/suit): its IMUs' orientations on the\n"
    "                     suit's segments, no ground truth (raw vs filtered figures only), no\n"
    "                     added noise unless asked; OUT.bvh in the suit's own skeleton\n"
    "  --board B          mps2-an386 (default: Cortex-M4F float image in QEMU), mps2-an385\n"
    "                     (Cortex-M3 fixed point in QEMU), stm32f405 (its image in QEMU's\n"
    "                     netduinoplus2), host (the same loop built for the\n"
    "                     host, float; fast), host-fixed; linux (suitkf-linux-board on this\n"
    "                     host, double, in real time, sensors and host link over TCP)\n"
    "  --protocol xbus    the sensors' protocol (Xbus MTData2, one message per sensor)\n"
    "  --transport uart   the sensor bus\n"
    "  --sensor-model F   a sensor-model file (data/sim/*.model: 'name = value', [Segment])\n"
    "  --PARAM VALUE      one sensor-model parameter for every segment (--noise-deg 2,\n"
    "                     --dropout-rate-hz 0.5, ...; see data/sim/default.model), or\n"
    "  --SEGMENT.PARAM V  for one segment (--LeftForeArm.noise-deg 3); later settings win,\n"
    "                     the file comes first\n"
    "  --seed N           the sensor model's seed (default 1): same seed, same run\n"
    "  --log OUT.skflog   the controller's pose frames (default: OUT with .skflog)\n"
    "  --plot DIR         SVG plots of --joints (default LeftLeg,RightForeArm): raw, filtered,\n"
    "                     truth\n"
    "  --elf IMAGE        the board's image (default: BUILD/mcu/board-B/suitkf-B.elf; linux:\n"
    "                     the suitkf-linux-board beside this program)\n"
    "  --priority P       linux: run the board's loop SCHED_FIFO at P (needs CAP_SYS_NICE)\n"
    "  --qemu PATH        qemu-system-arm\n"
    "  --timeout-s S      give up on QEMU after S seconds (default 600)\n"
    "  --uncertainty U    SetUncertainty(all segments) on the device before Start\n"
    "  --weight W         SetConstraintWeight(all segments) on the device before Start\n"
    "  --heading-alignment on|off  board host only, an experiment (off on the boards): each\n"
    "                     sensor's heading error estimated through the hinges\n"
    "  --calibrate t-pose the wearer calibrates first: 2 s in the clip skeleton's T-pose with\n"
    "                     CalibrateMounting(T-pose) sent after Start (the device averages 1 s\n"
    "                     of it), then 1 s turning into the clip; the suit's segment frames\n"
    "                     are the clip's own (no knowledge of its hinge axes); the figures\n"
    "                     cover the clip only\n"
    "  --first-frame N    the first clip frame simulated (default 1: CMU frame 0 is a T-pose;\n"
    "                     SUIT.csv: the first row, default 0)\n"
    "  --frames N         SUIT.csv: the rows simulated (default: to the end)\n"
    "  --loop-s S         CLIP: played forward and back until the motion lasts S seconds\n"
    "The firmware runs at the boards' rate (100 Hz): the clip is resampled to it and the output\n"
    "back to the clip's frames. OUT.bvh has the clip's skeleton and frame count.\n";

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "suitkf sim: %s\n", message.c_str());
  return code;
}

bool read_file(const std::string& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  *text = s.str();
  return true;
}

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  return out && (out << text) && out.flush();
}

bool to_number(const std::string& name, const std::string& text, double lo, double hi, double* out,
               std::string* error) {
  char* end = nullptr;
  *out = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(*out >= lo && *out <= hi)) {
    *error = "option " + name + ": '" + text + "' is not a number in [" + std::to_string(lo) +
             ", " + std::to_string(hi) + "]";
    return false;
  }
  return true;
}

struct Parsed {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  std::vector<std::pair<std::string, std::string>> sensor_params;  // in order
};

const char* const kOptions[] = {
    "--board",       "--protocol", "--transport", "--sensor-model", "--seed",
    "--report",      "--out",      "--log",       "--plot",         "--joints",
    "--elf",         "--qemu",     "--timeout-s", "--uncertainty",  "--weight",
    "--first-frame", "--frames",   "--priority",  "--calibrate",    "--heading-alignment",
    "--loop-s"};

bool parse(int argc, char** argv, Parsed* p, std::string* error) {
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.size() < 3 || a.compare(0, 2, "--") != 0) {
      p->positional.push_back(a);
      continue;
    }
    if (i + 1 >= argc) {
      *error = "option " + a + " needs a value";
      return false;
    }
    bool known = false;
    for (const char* o : kOptions) known = known || a == o;
    if (known) {
      p->options[a] = argv[++i];
    } else {
      p->sensor_params.emplace_back(a.substr(2), argv[++i]);
    }
  }
  return true;
}

std::string option(const Parsed& p, const char* name, const std::string& fallback = "") {
  const auto it = p.options.find(name);
  return it == p.options.end() ? fallback : it->second;
}

std::string replace_extension(const std::string& path, const std::string& ext) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  const bool has = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (has ? path.substr(0, dot) : path) + ext;
}

// Fills options from the command line; the exit code on failure (2: usage), 0 on success.
int configure(const Parsed& p, simrun::SimOptions* o, std::vector<std::string>* joints,
              std::string* error) {
  if (p.positional.size() != 1) {
    *error = "need one input: CLIP.bvh or SUIT.csv";
    return 2;
  }
  o->input = p.positional[0];
  o->board = option(p, "--board", o->board);
  o->protocol = option(p, "--protocol", o->protocol);
  o->transport = option(p, "--transport", o->transport);
  sim::SensorModelParams base;
  if (simrun::is_suit_recording(o->input)) {
    base.noise_deg = 0;  // the recording carries its sensors' own noise
    o->first_frame = 0;
  }
  o->model = simrun::uniform_sensor_model(*log::find_topology("suit23"), base);
  const std::string model_file = option(p, "--sensor-model");
  if (!model_file.empty()) {
    std::string text;
    if (!read_file(model_file, &text)) {
      *error = "cannot read " + model_file;
      return 2;
    }
    if (!simrun::parse_suit_sensor_model(text, &o->model, error)) {
      *error = model_file + ": " + *error;
      return 2;
    }
  }
  for (const auto& [name, value] : p.sensor_params) {
    if (!simrun::set_suit_sensor_param(name, value, &o->model, error)) {
      *error = "--" + name + ": " + *error;
      return 2;
    }
  }
  double v = 0;
  if (p.options.count("--seed")) {
    if (!to_number("--seed", option(p, "--seed"), 0, 9007199254740992.0, &v, error)) return 2;
    o->seed = static_cast<uint64_t>(v);
  }
  if (p.options.count("--timeout-s")) {
    if (!to_number("--timeout-s", option(p, "--timeout-s"), 1, 86400, &v, error)) return 2;
    o->run.timeout_s = static_cast<int>(v);
  }
  if (p.options.count("--first-frame")) {
    if (!to_number("--first-frame", option(p, "--first-frame"), 0, 1e9, &v, error)) return 2;
    o->first_frame = static_cast<int>(v);
  }
  if (p.options.count("--loop-s")) {
    if (!to_number("--loop-s", option(p, "--loop-s"), 1, 86400, &v, error)) return 2;
    o->loop_s = v;
  }
  if (p.options.count("--frames")) {
    if (!to_number("--frames", option(p, "--frames"), 3, 1e9, &v, error)) return 2;
    o->frames = static_cast<int>(v);
  }
  if (p.options.count("--priority")) {
    if (!to_number("--priority", option(p, "--priority"), 1, 99, &v, error)) return 2;
    o->run.priority = static_cast<int>(v);
  }
  if (p.options.count("--uncertainty")) {
    if (!to_number("--uncertainty", option(p, "--uncertainty"), 0, 1e6, &v, error)) return 2;
    o->uncertainty = static_cast<float>(v);
  }
  if (p.options.count("--calibrate")) {
    if (option(p, "--calibrate") != "t-pose") {
      *error = "option --calibrate: takes t-pose (the clips' rest pose)";
      return 2;
    }
    o->calibrate = true;
  }
  if (p.options.count("--heading-alignment")) {
    const std::string v = option(p, "--heading-alignment");
    if (v != "on" && v != "off") {
      *error = "--heading-alignment takes on or off";
      return 2;
    }
    o->run.heading_alignment = v == "on";
    if (o->run.heading_alignment && o->board != "host") {
      *error = "--heading-alignment on is an experiment of the board 'host' only";
      return 2;
    }
  }
  if (p.options.count("--weight")) {
    if (!to_number("--weight", option(p, "--weight"), 0, 1e6, &v, error)) return 2;
    o->constraint_weight = static_cast<float>(v);
  }
  const simrun::BoardInfo* board = simrun::find_board(o->board);
  if (board == nullptr) {
    *error = "unknown board '" + o->board + "'";
    return 2;
  }
  o->run.elf = option(p, "--elf", simrun::default_image_path(SUITKF_BUILD_DIR, *board));
  o->run.qemu = option(p, "--qemu", o->run.qemu);
  o->log_path = option(p, "--log", replace_extension(option(p, "--out"), ".skflog"));
  *joints = Args::split_list(option(p, "--joints", "LeftLeg,RightForeArm"));
  if (simrun::is_suit_recording(o->input) && !option(p, "--plot").empty()) {
    *error = "--plot draws the truth beside raw and filtered: it needs a clip, not a recording";
    return 2;
  }
  if (option(p, "--report").empty() || option(p, "--out").empty()) {
    *error = "need --report REPORT.json and --out OUT.bvh";
    return 2;
  }
  return 0;
}

}  // namespace

int run_sim(int argc, char** argv) {
  for (int i = 0; i < argc; ++i) {
    if (std::string(argv[i]) == "--help") {
      std::fputs(kSimUsage, stdout);
      return 0;
    }
  }
  Parsed p;
  std::string error;
  if (!parse(argc, argv, &p, &error)) return fail(error, 2);
  simrun::SimOptions o;
  std::vector<std::string> joints;
  if (const int code = configure(p, &o, &joints, &error)) return fail(error, code);

  char work[] = "/tmp/suitkf-sim-XXXXXX";  // short: the QEMU sockets' paths
  if (::mkdtemp(work) == nullptr) return fail("cannot create a work directory in /tmp", 1);
  o.run.work_dir = work;
  simrun::SimResult r;
  const bool ok = simrun::run_simulation(o, &r, &error);
  ::unlink((o.run.work_dir + "/qemu-console.txt").c_str());
  ::rmdir(work);
  if (!ok) return fail(error, r.bad_input ? 2 : 1);

  const std::string out = option(p, "--out"), report = option(p, "--report");
  if (!write_file(out, bvh::write(r.out_clip))) return fail("cannot write " + out, 1);
  if (!write_file(report, simrun::report_json(o, r))) return fail("cannot write " + report, 1);
  std::fputs(simrun::report_table(o, r).c_str(), stdout);
  const std::string plot_dir = option(p, "--plot");
  if (!plot_dir.empty()) {
    std::vector<std::string> written;
    if (!simrun::write_sim_plots(r, joints, plot_dir, &written, &error)) return fail(error, 2);
    for (const std::string& w : written) std::printf("plot: %s\n", w.c_str());
  }
  std::printf("wrote %s (the %s skeleton, %d frames), %s, log %s\n", out.c_str(),
              r.input.recording ? "suit's" : "clip's", r.out_clip.frame_count, report.c_str(),
              o.log_path.c_str());
  return 0;
}

}  // namespace suitkf::cli
