// The Linux board's calibration store: one file, replaced atomically (written beside it, then
// renamed over it), so that a crash while saving leaves the old calibration or the new one.
#pragma once

#include <string>
#include <utility>

#include "suitkf/firmware/calibration_record.hpp"

namespace suitkf::linux_board {

class FileConfigStore final : public firmware::ConfigStore {
 public:
  explicit FileConfigStore(std::string path) : path_(std::move(path)) {}
  // A missing file reads as empty; false only when it exists and cannot be read.
  bool load(uint8_t* out, size_t capacity, size_t* size) override;
  bool save(const uint8_t* data, size_t size) override;

 private:
  std::string path_;
};

}  // namespace suitkf::linux_board
