// What both seed generators share: a failure flag with a message, and a corpus directory that
// takes seeds as numbered files.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace suitkf::fuzz {

// Set by the generator's main() before anything is written; failures are printed under it.
inline const char* g_program = "seed generator";
inline bool g_ok = true;

inline void fail(const std::string& what) {
  std::fprintf(stderr, "%s: %s\n", g_program, what.c_str());
  g_ok = false;
}

class Corpus {
 public:
  using Bytes = std::vector<uint8_t>;
  Corpus(const std::filesystem::path& root, const char* target) : dir_(root / target) {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) fail("cannot create " + dir_.string() + ": " + ec.message());
  }
  void add(const std::string& s) { add(Bytes(s.begin(), s.end())); }
  void add(const Bytes& b) {
    if (b.empty()) fail("an empty seed for " + dir_.string());
    const std::filesystem::path p = dir_ / ("seed-" + std::to_string(n_++));
    std::ofstream f(p, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
    if (!f) fail("cannot write " + p.string());
  }
  // Stream targets read byte 0 as the chunking seed: one seed per chunk pattern.
  void add_stream(const Bytes& b) {
    for (uint8_t chunk_seed : {0, 1, 77}) {
      Bytes s = {chunk_seed};
      s.insert(s.end(), b.begin(), b.end());
      add(s);
    }
  }

 private:
  std::filesystem::path dir_;
  int n_ = 0;
};

}  // namespace suitkf::fuzz
