#include "suitkf/simrun/sim_plots.hpp"

#include <cmath>
#include <fstream>

#include "suitkf/plot/svg_plot.hpp"

namespace suitkf::simrun {
namespace {

plot::Series series(const std::string& name, const std::vector<double>& x,
                    const std::vector<double>& y, const char* color, bool dashed) {
  plot::Series s;
  s.name = name;
  s.x = x;
  s.y = y;
  s.color = color;
  s.dashed = dashed;
  return s;
}

std::vector<double> minus(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> out;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) out.push_back(std::fabs(a[i] - b[i]));
  return out;
}

}  // namespace

bool write_sim_plots(const SimResult& r, const std::vector<std::string>& joints,
                     const std::string& dir, std::vector<std::string>* written,
                     std::string* error) {
  const ClipInput& in = r.input;
  if (in.recording) {
    *error = "--plot draws the truth beside raw and filtered: it needs a clip, not a recording";
    return false;
  }
  for (const std::string& joint : joints) {
    const std::vector<double> truth = joint_angle_deg(in.clip, in.map, joint, in.first_frame);
    if (truth.empty()) {
      *error = "joint '" + joint + "' carries no sensor (choose among the report's joints)";
      return false;
    }
    const std::vector<double> raw = joint_angle_deg(r.raw_clip, in.map, joint, in.first_frame);
    const std::vector<double> filtered = joint_angle_deg(r.out_clip, in.map, joint, in.first_frame);
    std::vector<double> t;
    for (size_t i = 0; i < truth.size(); ++i) t.push_back((in.first_frame + i) / in.clip_rate_hz);
    plot::Plot angles;
    angles.title = joint + ": joint angle (rotation relative to its nearest sensed ancestor)";
    angles.x_label = "time (s)";
    angles.y_label = "angle (deg)";
    angles.series = {series("raw sensors", t, raw, "#bbbbbb", false),
                     series("filtered (firmware)", t, filtered, "#1f77b4", false),
                     series("truth (clip)", t, truth, "#000000", true)};
    plot::Plot errors;
    errors.title = joint + ": |angle - truth's angle|";
    errors.x_label = "time (s)";
    errors.y_label = "error (deg)";
    errors.series = {series("raw sensors", t, minus(raw, truth), "#bbbbbb", false),
                     series("filtered", t, minus(filtered, truth), "#1f77b4", false)};
    const std::string path = dir + "/sim_" + joint + ".svg";
    std::ofstream file(path, std::ios::binary);
    if (!file || !(file << plot::render_svg_stack({angles, errors})) || !file.flush()) {
      *error = "cannot write " + path;
      return false;
    }
    written->push_back(path);
  }
  return true;
}

}  // namespace suitkf::simrun
