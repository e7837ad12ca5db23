// suitkf flash, without a chip: nothing here can flash an STM32F405 (no probe, no board), so these
// tests check what the command would run (--dry-run prints it) and the checks it makes on an
// image before running anything, on images written here: a sane one, and corrupt ones that must
// be rejected with an error that says what is wrong. Without --dry-run and without the tool on
// PATH it must refuse, naming the tool. (flash_dry_run_accepts_the_stm32f405_image, in
// CMakeLists.txt, runs the check on the real board image.)
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int status = -1;
  std::string out;  // stdout and stderr
};

CliRun suitkf(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + " '" SUITKF_CLI "' " + args + " 2>&1";
  CliRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p) != nullptr) r.out += buf;
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

void put32(std::vector<uint8_t>* b, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) (*b)[at + i] = static_cast<uint8_t>(v >> (8 * i));
}

// A .bin as the STM32F405 link makes it: initial SP in SRAM, reset vector a Thumb address in it.
std::vector<uint8_t> image(uint32_t sp = 0x20009570u, uint32_t reset = 0x08000199u,
                           size_t size = 4096) {
  std::vector<uint8_t> b(size, 0);
  if (size >= 8) {
    put32(&b, 0, sp);
    put32(&b, 4, reset);
  }
  return b;
}

class FlashCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("suitkf_flash_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::vector<uint8_t>& bytes) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    return p;
  }
  fs::path dir_;
};

TEST_F(FlashCli, DryRunPrintsTheOpenOcdCommandByDefault) {
  const std::string bin = write("ok.bin", image());
  const CliRun r = suitkf("flash --board stm32f405 --dry-run --image " + bin);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("vector table ok"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("openocd -f interface/stlink.cfg -f target/stm32f4x.cfg -c 'program " + bin +
                       " verify reset exit 0x08000000'\n"),
            std::string::npos)
      << r.out;
}

TEST_F(FlashCli, DryRunPrintsTheDfuUtilAndStFlashCommands) {
  const std::string bin = write("ok.bin", image());
  CliRun r = suitkf("flash --board stm32f405 --via dfu-util --dry-run --image " + bin);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("dfu-util -a 0 -s 0x08000000:leave -D " + bin + "\n"), std::string::npos)
      << r.out;
  r = suitkf("flash --board stm32f405 --via st-flash --dry-run --image " + bin);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("st-flash write " + bin + " 0x08000000\n"), std::string::npos) << r.out;
}

TEST_F(FlashCli, RejectsAnInitialStackPointerOutsideRam) {
  const CliRun r = suitkf("flash --board stm32f405 --dry-run --image " +
                          write("bad_sp.bin", image(0xFFFFFFFFu)));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("initial SP 0xFFFFFFFF is not an 8-byte aligned address in RAM"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("openocd"), std::string::npos) << "no command for a bad image: " << r.out;
}

TEST_F(FlashCli, RejectsAnEvenOrOutOfImageResetVector) {
  CliRun r = suitkf("flash --board stm32f405 --dry-run --image " +
                    write("even.bin", image(0x20009570u, 0x08000198u)));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("reset vector 0x08000198 is even"), std::string::npos) << r.out;
  // Linked for the MPS2 boards' address 0, not for the STM32's flash.
  r = suitkf("flash --board stm32f405 --dry-run --image " +
             write("mps2.bin", image(0x20009570u, 0x00000199u)));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("reset vector 0x00000199 is outside the image"), std::string::npos) << r.out;
}

TEST_F(FlashCli, RejectsATruncatedOrOversizedImage) {
  CliRun r = suitkf("flash --board stm32f405 --dry-run --image " +
                    write("short.bin", std::vector<uint8_t>{0x70, 0x95, 0x00}));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("too short for a vector table"), std::string::npos) << r.out;
  r = suitkf("flash --board stm32f405 --dry-run --image " +
             write("huge.bin", image(0x20009570u, 0x08000199u, 1024 * 1024 + 4)));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("more than the 1048576 bytes of STM32F405RG flash"), std::string::npos)
      << r.out;
}

TEST_F(FlashCli, RejectsAFileThatIsNotAnElfWhereTheElfShouldBe) {
  const std::string bin = write("img.bin", image());
  write("img.elf", {'n', 'o', 't', ' ', 'e', 'l', 'f'});
  const CliRun r = suitkf("flash --board stm32f405 --dry-run --image " + bin);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("not a 32-bit little-endian ELF file"), std::string::npos) << r.out;
}

TEST_F(FlashCli, WithoutTheToolItRefusesAndNamesIt) {
  const std::string bin = write("ok.bin", image());
  // An empty PATH: no openocd, no st-flash (this machine has neither a probe nor a chip).
  const CliRun r =
      suitkf("flash --board stm32f405 --via st-flash --image " + bin, "PATH=" + dir_.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("st-flash is not installed (Debian: apt-get install stlink-tools)"),
            std::string::npos)
      << r.out;
}

TEST_F(FlashCli, UsageErrors) {
  EXPECT_EQ(suitkf("flash --dry-run").status, 2);
  const CliRun board = suitkf("flash --board mps2-an386 --dry-run");
  EXPECT_EQ(board.status, 2);
  EXPECT_NE(board.out.find("no flashable board 'mps2-an386'"), std::string::npos) << board.out;
  const CliRun via = suitkf("flash --board stm32f405 --via jtag --dry-run");
  EXPECT_EQ(via.status, 2);
  EXPECT_NE(via.out.find("--via jtag: openocd, dfu-util or st-flash"), std::string::npos)
      << via.out;
}

}  // namespace
