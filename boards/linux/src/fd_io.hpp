// Small file-descriptor helpers of the Linux board's own files (gadget endpoints, configfs).
#pragma once

#include <atomic>
#include <cstddef>
#include <string>

namespace suitkf::linux_board {

// Writes all of data, retrying short writes and EINTR (unless *give_up is set); false on any other
// error (errno set).
bool write_all(int fd, const void* data, size_t size, const std::atomic<bool>* give_up = nullptr);
void pause_ms(long ms);
// Writes value to a (configfs or sysfs) file; false with *error naming the file.
bool write_file(const std::string& path, const std::string& value, std::string* error);
// The file's contents without the trailing newline; empty if it cannot be read.
std::string read_file(const std::string& path);

}  // namespace suitkf::linux_board
