#include "suitkf/simrun/recording_input.hpp"

#include "suitkf/io/suit_recording.hpp"
#include "suitkf/log/known_topologies.hpp"

namespace suitkf::simrun {

bool is_suit_recording(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".csv") == 0;
}

bool load_recording_input(const std::string& path, double board_rate_hz, int first_row, int rows,
                          ClipInput* out, std::string* error) {
  io::SuitRecording rec;
  io::LoadError err;
  if (!io::load_suit_recording(path, &rec, &err)) {
    *error = path + ":" + std::to_string(err.line) + ": " + err.message;
    return false;
  }
  const int available = rec.row_count() - first_row;
  const int n = rows > 0 && rows < available ? rows : available;
  if (first_row < 0 || n < 3) {
    *error = path + ": needs at least 3 rows from row " + std::to_string(first_row) + ", has " +
             std::to_string(rec.row_count());
    return false;
  }
  const double span = rec.time_s[first_row + n - 1] - rec.time_s[first_row];
  if (!(span > 0)) {
    *error = path + ": the rows' times do not increase";
    return false;
  }
  const log::KnownTopology& suit = *log::find_topology("suit23");
  ClipInput in;
  in.recording = true;
  in.first_frame = first_row;
  in.clip_rate_hz = (n - 1) / span;
  in.board_rate_hz = board_rate_hz;
  in.recorded.assign(suit.count, false);
  std::vector<int> column(suit.count, -1);
  for (int c = 0; c < rec.segment_count(); ++c) {
    const int seg = io::suit23_segment_for(rec.segment_names[c]);
    if (seg >= 0 && suit.segments[seg].has_sensor) {
      column[seg] = c;
      in.recorded[seg] = true;
    }
  }
  OrientationSeq truth(n, std::vector<Eigen::Quaterniond>(suit.count));
  for (int r = 0; r < n; ++r) {
    for (int s = 0; s < suit.count; ++s) {
      if (column[s] < 0) {
        truth[r][s] = Eigen::Quaterniond::Identity();  // no data: its sensor is silent
        continue;
      }
      const double* q = rec.at(first_row + r, column[s]).q_wxyz;
      truth[r][s] = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
    }
  }
  in.truth_board = resample(truth, in.clip_rate_hz, board_rate_hz,
                            resampled_count(n, in.clip_rate_hz, board_rate_hz));
  *out = std::move(in);
  return true;
}

}  // namespace suitkf::simrun
