#include "suitkf/boards/linux/file_config_store.hpp"

#include <cerrno>
#include <cstdio>

namespace suitkf::linux_board {

bool FileConfigStore::load(uint8_t* out, size_t capacity, size_t* size) {
  *size = 0;
  std::FILE* f = std::fopen(path_.c_str(), "rb");
  if (f == nullptr) return errno == ENOENT;
  *size = std::fread(out, 1, capacity, f);
  const bool ok = !std::ferror(f);
  std::fclose(f);
  return ok;
}

bool FileConfigStore::save(const uint8_t* data, size_t size) {
  const std::string temp = path_ + ".new";
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  if (f == nullptr) return false;
  const bool written = std::fwrite(data, 1, size, f) == size && std::fflush(f) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    std::remove(temp.c_str());
    return false;
  }
  return std::rename(temp.c_str(), path_.c_str()) == 0;
}

}  // namespace suitkf::linux_board
