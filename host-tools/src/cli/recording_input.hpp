// A recording of any suit with its sensor map, as suitkf calibrate and suitkf edit read them
// (docs/recording_format.md), on the suit the boards run (boards/common).
#pragma once

#include <optional>
#include <string>

#include "suitkf/edit/recording_clip.hpp"
#include "suitkf/io/sensor_map.hpp"
#include "suitkf/io/suit_recording.hpp"

namespace suitkf::cli {

struct RecordingInput {
  io::SuitRecording recording;
  io::SensorMap map;
  edit::RecordingOnSuit on_suit;  // points into this object: do not copy it

  RecordingInput() = default;
  RecordingInput(const RecordingInput&) = delete;
  RecordingInput& operator=(const RecordingInput&) = delete;
};

// Reads the recording and the map (default: data/suit's names, Z up) and resolves it on suit23.
// false after one error line "suitkf <command>: ...".
bool load_recording_input(const char* command, const std::string& path,
                          const std::optional<std::string>& map_path, RecordingInput* out);

}  // namespace suitkf::cli
