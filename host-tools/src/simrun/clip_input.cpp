#include "suitkf/simrun/clip_input.hpp"

namespace suitkf::simrun {

bool load_clip_input(const std::string& path, double board_rate_hz, int first_frame, ClipInput* out,
                     std::string* error) {
  bvh::ParseResult r = bvh::read_file(path);
  if (!r.ok()) {
    *error = path + ":" + std::to_string(r.error.line) + ": " + r.error.message;
    return false;
  }
  ClipInput in;
  in.clip = std::move(r.clip);
  if (!(in.clip.frame_time_s > 0) || first_frame < 0 || in.clip.frame_count < first_frame + 3) {
    *error =
        path + ": needs a frame time and at least " + std::to_string(first_frame + 3) + " frames";
    return false;
  }
  if (!sim::retarget_to_suit23(in.clip, &in.map, error)) {
    *error = path + ": " + *error;
    return false;
  }
  in.first_frame = first_frame;
  in.clip_rate_hz = 1.0 / in.clip.frame_time_s;
  in.board_rate_hz = board_rate_hz;
  OrientationSeq truth = sim::suit_truth(in.clip, in.map);
  truth.erase(truth.begin(), truth.begin() + first_frame);
  const int frames = static_cast<int>(truth.size());
  in.truth_board = resample(truth, in.clip_rate_hz, board_rate_hz,
                            resampled_count(frames, in.clip_rate_hz, board_rate_hz));
  *out = std::move(in);
  return true;
}

}  // namespace suitkf::simrun
