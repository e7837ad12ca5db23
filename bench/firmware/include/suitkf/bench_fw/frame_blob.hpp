// The input of the firmware benchmark images: frames of sensor samples as a flat blob that
// `suitkf bench firmware` writes from the real suit recording and QEMU's generic loader puts into
// the image's RAM at kBlobAddress before the CPU starts (-device loader,force-raw=on). The image
// reads it in place; nothing is linked in, so the same image runs on any recording.
//
// Layout (little endian, 4-byte aligned): BlobHeader, then `frames` x `segments` BlobSample.
#pragma once

#include <cstdint>

namespace suitkf::bench_fw {

inline constexpr uint32_t kBlobMagic = 0x424B4653u;  // "SFKB"
inline constexpr uint32_t kBlobVersion = 1;
// Above the images' data, bss and stack (all within the first MiB of the MPS2 boards' 4 MiB RAM
// at 0x20000000), below its end.
inline constexpr uint32_t kBlobAddress = 0x20200000u;
inline constexpr uint32_t kBlobCapacity = 0x00200000u;

inline constexpr uint32_t kSampleOrientation = 1u << 0;
inline constexpr uint32_t kSampleRate = 1u << 1;

struct BlobHeader {
  uint32_t magic;
  uint32_t version;
  uint32_t frames;
  uint32_t segments;
};

struct BlobSample {
  uint32_t flags;       // kSampleOrientation, kSampleRate; 0: no sample this frame
  float q_wxyz[4];      // q_world_sensor
  float rate_rad_s[3];  // gyro, sensor frame
};

static_assert(sizeof(BlobHeader) == 16, "blob header layout");
static_assert(sizeof(BlobSample) == 32, "blob sample layout");

}  // namespace suitkf::bench_fw
