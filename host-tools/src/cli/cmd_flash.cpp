// suitkf flash --board stm32f405 [--via openocd|dfu-util|st-flash] [--dry-run] [--image FILE]
//
// Puts a board image on a chip. Without --image it builds the hardware image (the stm32f405-hw
// configuration of boards/: no semihosting, whose BKPT would fault without a debugger) in the
// build tree's mcu/board-stm32f405-hw. Before running any tool it checks the image against the
// part: the .bin within the part's flash; the .elf beside it (if there is one) within flash and
// RAM; the vector table sane (initial SP inside RAM and 8-byte aligned, reset vector a Thumb
// address inside the image). Then it runs the tool:
//   openocd  -f interface/stlink.cfg -f target/stm32f4x.cfg
//            -c "program IMAGE.bin verify reset exit 0x08000000"     (ST-LINK, SWD)
//   dfu-util -a 0 -s 0x08000000:leave -D IMAGE.bin                  (the ROM's USB DFU bootloader)
//   st-flash write IMAGE.bin 0x08000000                              (ST-LINK, stlink-tools)
// --dry-run checks the image and prints the command instead of running it.
// Exit status: 0 flashed (or dry run passed), 1 the build, a check or the tool failed, 2 usage.
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "args.hpp"
#include "commands.hpp"

extern char** environ;

namespace suitkf::cli {

// ---- shared with bench firmware (commands.hpp) ----

int run_tool(const std::vector<std::string>& argv, const std::string& log_path) {
  std::vector<std::string> copy = argv;
  std::vector<char*> args;
  for (auto& a : copy) args.push_back(a.data());
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!log_path.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND,
                                     0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return 127;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool build_mcu_project(const std::string& source_dir, const std::string& binary_dir,
                       const std::string& toolchain, const std::vector<std::string>& cache_args,
                       std::string* error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(binary_dir).parent_path(), ec);
  const std::string log = binary_dir + ".log";
  std::remove(log.c_str());
  if (!fs::exists(fs::path(binary_dir) / "CMakeCache.txt")) {
    std::vector<std::string> configure = {"cmake",    "-S",          source_dir, "-B",
                                          binary_dir, "--toolchain", toolchain};
    for (const auto& a : cache_args) configure.push_back("-D" + a);
    if (run_tool(configure, log) != 0) {
      *error = "configuring " + binary_dir + " failed (see " + log + ")";
      return false;
    }
  }
  if (run_tool({"cmake", "--build", binary_dir}, log) != 0) {
    *error = "building " + binary_dir + " failed (see " + log + ")";
    return false;
  }
  return true;
}

namespace {

bool read_file(const std::string& path, std::vector<uint8_t>* out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  out->assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  return true;
}

uint32_t le32(const uint8_t* p) {
  return uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
}
uint16_t le16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | p[1] << 8); }

}  // namespace

bool read_mcu_image_size(const std::string& elf, McuImageSize* size, std::string* error) {
  std::vector<uint8_t> b;
  if (!read_file(elf, &b)) {
    *error = "cannot read " + elf;
    return false;
  }
  // ELF32, little endian (ELF specification, "ELF Header" and "Sections").
  if (b.size() < 52 ||
      std::memcmp(b.data(),
                  "\x7f"
                  "ELF",
                  4) != 0 ||
      b[4] != 1 || b[5] != 1) {
    *error = elf + ": not a 32-bit little-endian ELF file";
    return false;
  }
  const uint32_t shoff = le32(&b[32]);
  const uint16_t shentsize = le16(&b[46]), shnum = le16(&b[48]), shstrndx = le16(&b[50]);
  if (shentsize < 40 || shstrndx >= shnum ||
      uint64_t{shoff} + uint64_t{shnum} * shentsize > b.size()) {
    *error = elf + ": section header table out of the file";
    return false;
  }
  const uint8_t* strtab_hdr = &b[shoff + uint32_t{shstrndx} * shentsize];
  const uint32_t stroff = le32(strtab_hdr + 16), strsize = le32(strtab_hdr + 20);
  if (uint64_t{stroff} + strsize > b.size()) {
    *error = elf + ": section names out of the file";
    return false;
  }
  McuImageSize s;
  for (uint16_t i = 0; i < shnum; ++i) {
    const uint8_t* h = &b[shoff + uint32_t{i} * shentsize];
    const uint32_t name = le32(h);
    if (name >= strsize) continue;
    const char* n = reinterpret_cast<const char*>(&b[stroff + name]);
    const std::string sec(n, strnlen(n, strsize - name));
    const uint32_t bytes = le32(h + 20);
    if (sec == ".isr_vector" || sec == ".text" || sec == ".ARM.exidx" || sec == ".preinit_array" ||
        sec == ".init_array" || sec == ".fini_array") {
      s.flash += bytes;
    } else if (sec == ".data") {
      s.flash += bytes;
      s.ram += bytes;
    } else if (sec == ".bss" || sec == ".stack") {
      s.ram += bytes;
    }
  }
  *size = s;
  return true;
}

namespace {

// A part: its flash (where the image goes) and its RAM (what the linker script gives the image).
struct Part {
  const char* board;
  const char* description;
  uint32_t flash_origin, flash_size;
  uint32_t ram_origin, ram_size;
};

// STM32F405RG: 1 MiB flash at 0x08000000, SRAM1+SRAM2 128 KiB at 0x20000000 (RM0090 2.3, 2.4;
// boards/stm32f405/linker.ld, which leaves the 64 KiB CCM out).
constexpr Part kParts[] = {
    {"stm32f405", "STM32F405RG", 0x08000000u, 1024u * 1024u, 0x20000000u, 128u * 1024u},
};

const Part* find_part(const std::string& board) {
  for (const Part& p : kParts)
    if (board == p.board) return &p;
  return nullptr;
}

std::string hex(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", v);
  return buf;
}

// The checks, on the bytes that go into flash (and the ELF's sizes if there is one).
bool check_image(const Part& part, const std::vector<uint8_t>& bin, const McuImageSize* elf,
                 std::string* error) {
  if (bin.size() < 8) {
    *error = "the image is " + std::to_string(bin.size()) +
             " bytes, too short for a vector table (initial SP and reset vector)";
    return false;
  }
  if (bin.size() > part.flash_size) {
    *error = "the image is " + std::to_string(bin.size()) + " bytes, more than the " +
             std::to_string(part.flash_size) + " bytes of " + part.description + " flash";
    return false;
  }
  if (elf != nullptr && elf->flash > part.flash_size) {
    *error = "the image needs " + std::to_string(elf->flash) + " bytes of flash, the part has " +
             std::to_string(part.flash_size);
    return false;
  }
  if (elf != nullptr && elf->ram > part.ram_size) {
    *error = "the image needs " + std::to_string(elf->ram) + " bytes of RAM, the part has " +
             std::to_string(part.ram_size);
    return false;
  }
  const uint32_t sp = le32(&bin[0]), reset = le32(&bin[4]);
  if (sp <= part.ram_origin || sp > part.ram_origin + part.ram_size || (sp & 7u) != 0) {
    *error = "vector table: initial SP " + hex(sp) + " is not an 8-byte aligned address in RAM (" +
             hex(part.ram_origin) + ".." + hex(part.ram_origin + part.ram_size) +
             "): not an image for this part, or corrupt";
    return false;
  }
  if ((reset & 1u) == 0) {
    *error = "vector table: reset vector " + hex(reset) +
             " is even (a Cortex-M runs Thumb code only: bit 0 must be set): corrupt image";
    return false;
  }
  const uint32_t target = reset & ~1u;
  if (target < part.flash_origin + 8u || target >= part.flash_origin + bin.size()) {
    *error = "vector table: reset vector " + hex(reset) + " is outside the image (" +
             hex(part.flash_origin) + ".." + hex(part.flash_origin + uint32_t(bin.size())) +
             "): not linked for " + hex(part.flash_origin) + ", or corrupt";
    return false;
  }
  return true;
}

std::vector<std::string> tool_command(const std::string& via, const Part& part,
                                      const std::string& bin) {
  const std::string at = hex(part.flash_origin);
  if (via == "openocd") {
    return {"openocd",
            "-f",
            "interface/stlink.cfg",
            "-f",
            "target/stm32f4x.cfg",
            "-c",
            "program " + bin + " verify reset exit " + at};
  }
  if (via == "dfu-util") return {"dfu-util", "-a", "0", "-s", at + ":leave", "-D", bin};
  return {"st-flash", "write", bin, at};
}

std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-./:=+,@") == std::string::npos) {
    return s;
  }
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool on_path(const std::string& tool) {
  const char* path = std::getenv("PATH");
  std::string p = path != nullptr ? path : "";
  size_t start = 0;
  while (start <= p.size()) {
    const size_t end = p.find(':', start);
    const std::string dir =
        p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty() && ::access((dir + "/" + tool).c_str(), X_OK) == 0) return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

constexpr const char* kFlashUsage =
    "usage: suitkf flash --board stm32f405 [--via openocd|dfu-util|st-flash] [--dry-run] "
    "[--image FILE.bin|FILE.elf]\n";

}  // namespace

int run_flash(int argc, char** argv) {
  namespace fs = std::filesystem;
  Args args(argc, argv);
  std::string error;
  std::optional<std::string> board, via, image;
  if (!args.take_value("--board", &board, &error) || !args.take_value("--via", &via, &error) ||
      !args.take_value("--image", &image, &error)) {
    std::fprintf(stderr, "suitkf flash: %s\n%s", error.c_str(), kFlashUsage);
    return 2;
  }
  const bool dry_run = args.take_flag("--dry-run");
  std::vector<std::string> rest;
  if (args.take_flag("--help")) {
    std::fputs(kFlashUsage, stdout);
    return 0;
  }
  if (!args.positionals(&rest, &error) || !rest.empty() || !board) {
    std::fprintf(
        stderr, "suitkf flash: %s\n%s",
        !error.empty() ? error.c_str() : (!board ? "--board is required" : "extra arguments"),
        kFlashUsage);
    return 2;
  }
  const Part* part = find_part(*board);
  if (part == nullptr) {
    std::fprintf(stderr,
                 "suitkf flash: no flashable board '%s' (stm32f405; the MPS2 boards run in QEMU "
                 "only)\n",
                 board->c_str());
    return 2;
  }
  const std::string tool = via.value_or("openocd");
  if (tool != "openocd" && tool != "dfu-util" && tool != "st-flash") {
    std::fprintf(stderr, "suitkf flash: --via %s: openocd, dfu-util or st-flash\n", tool.c_str());
    return 2;
  }

  // The image: the .bin goes to flash; the .elf (given, or beside the .bin) gives RAM use.
  std::string bin_path, elf_path;
  if (image) {
    const fs::path p(*image);
    if (p.extension() == ".elf") {
      elf_path = p.string();
      bin_path = fs::path(p).replace_extension(".bin").string();
      if (!fs::exists(bin_path)) {
        std::fprintf(stderr, "suitkf flash: %s has no %s beside it (the build writes both)\n",
                     elf_path.c_str(), bin_path.c_str());
        return 1;
      }
    } else {
      bin_path = p.string();
      const fs::path e = fs::path(p).replace_extension(".elf");
      if (fs::exists(e)) elf_path = e.string();
    }
  } else {
    const std::string dir = std::string(SUITKF_MCU_BUILD_DIR) + "/board-" + part->board + "-hw";
    std::fprintf(stderr, "suitkf flash: building %s (no semihosting) in %s\n", part->board,
                 dir.c_str());
    if (!build_mcu_project(std::string(SUITKF_SOURCE_DIR) + "/boards", dir,
                           std::string(SUITKF_SOURCE_DIR) + "/cmake/toolchains/cortex-m4f.cmake",
                           {std::string("SUITKF_BOARD=") + part->board, "SUITKF_SEMIHOSTING=OFF"},
                           &error)) {
      std::fprintf(stderr, "suitkf flash: %s\n", error.c_str());
      return 1;
    }
    bin_path = dir + "/suitkf-" + part->board + ".bin";
    elf_path = dir + "/suitkf-" + part->board + ".elf";
  }
  bin_path = fs::absolute(bin_path).string();

  std::vector<uint8_t> bin;
  if (!read_file(bin_path, &bin)) {
    std::fprintf(stderr, "suitkf flash: cannot read %s\n", bin_path.c_str());
    return 1;
  }
  McuImageSize size;
  const bool have_elf = !elf_path.empty();
  if (have_elf && !read_mcu_image_size(elf_path, &size, &error)) {
    std::fprintf(stderr, "suitkf flash: %s\n", error.c_str());
    return 1;
  }
  if (!check_image(*part, bin, have_elf ? &size : nullptr, &error)) {
    std::fprintf(stderr, "suitkf flash: %s: %s\n", bin_path.c_str(), error.c_str());
    return 1;
  }
  if (have_elf) {
    std::printf("%s: %zu bytes; flash %u of %u bytes, RAM %u of %u bytes (%s); vector table ok\n",
                bin_path.c_str(), bin.size(), size.flash, part->flash_size, size.ram,
                part->ram_size, part->description);
  } else {
    std::printf("%s: %zu bytes of %u of flash (%s); vector table ok; RAM not checked (no .elf)\n",
                bin_path.c_str(), bin.size(), part->flash_size, part->description);
  }

  const std::vector<std::string> cmd = tool_command(tool, *part, bin_path);
  std::string line;
  for (const auto& a : cmd) line += (line.empty() ? "" : " ") + shell_quote(a);
  if (dry_run) {
    std::printf("%s\n", line.c_str());
    return 0;
  }
  if (!on_path(cmd[0])) {
    std::fprintf(stderr, "suitkf flash: %s is not installed (Debian: apt-get install %s)\n",
                 cmd[0].c_str(), cmd[0] == "st-flash" ? "stlink-tools" : cmd[0].c_str());
    return 1;
  }
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
  const int rc = run_tool(cmd, "");
  if (rc != 0) {
    std::fprintf(stderr, "suitkf flash: %s exited with status %d\n", cmd[0].c_str(), rc);
    return 1;
  }
  return 0;
}

}  // namespace suitkf::cli
