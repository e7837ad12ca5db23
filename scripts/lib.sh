# Shared by scripts/test and scripts/demo: install what is missing, configure and build the host tree.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD="$ROOT/build/host"
JOBS=$(nproc 2>/dev/null || echo 2)

# Debian packages the build and the tests need.
PACKAGES=(cmake g++ make pkg-config libeigen3-dev libgtest-dev googletest
  gcc-arm-none-eabi libnewlib-arm-none-eabi binutils-arm-none-eabi qemu-system-arm
  libusb-1.0-0-dev libhidapi-dev libserialport-dev umockdev libumockdev-dev
  qemu-system-x86 busybox-static cpio kmod clang-14 libclang-rt-14-dev chromium chromium-driver)

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  # npm fetches three.js for suitkf view at build time; a machine with its own Node.js has npm
  # already, and Debian's npm package would clash with it.
  command -v npm >/dev/null 2>&1 || missing+=(npm)
  if ((${#missing[@]})); then
    echo "installing: ${missing[*]}"
    if [ "$(id -u)" -ne 0 ]; then
      echo "error: missing packages (${missing[*]}); run as root or install them" >&2
      exit 1
    fi
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
  fi
}

build_host() {
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$BUILD" -j "$JOBS"
}

# The in-process suites of what takes outside input, under AddressSanitizer and
# UndefinedBehaviorSanitizer (ctest label sanitize; tests/CMakeLists.txt lists them).
SANITIZE_BUILD="$ROOT/build/sanitize"
build_sanitize() {
  cmake -S "$ROOT" -B "$SANITIZE_BUILD" -DSUITKF_SANITIZE=ON -DCMAKE_BUILD_TYPE=None \
    -DCMAKE_CXX_FLAGS="-O1 -g1" -DCMAKE_C_FLAGS="-O1 -g1" >/dev/null
  cmake --build "$SANITIZE_BUILD" -j "$JOBS" --target sanitize_tests
}
