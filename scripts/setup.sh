#!/usr/bin/env bash
# Shared set-up for run.sh and test.sh: install missing Debian packages, configure, build.
#   scripts/setup.sh BUILD_DIR [extra cmake args...]
set -euo pipefail

# Debian packages tfwb builds and tests with. Installed only when missing.
TFWB_PACKAGES=(
  cmake g++ make pkg-config
  zlib1g-dev libopencv-dev libopencv-videoio-dev nlohmann-json3-dev libcli11-dev libglm-dev
  libglfw3-dev libosmesa6-dev libegl-dev libgl-dev libimgui-dev
  libgtest-dev libbenchmark-dev
  libgdcm-dev libgdcm-tools libpugixml-dev liblz4-dev liblzma-dev
  teem-apps xvfb xauth x11-utils python3-pydicom python3-numpy  # x11-utils: xdpyinfo for tests/support/with_xvfb.sh
  clang libclang-rt-14-dev  # libFuzzer for fuzz/run.sh, which test.sh runs
  paraview python3-paraview  # pvpython, pvbatch, mpiexec; and VTK 9.2 (vtkmodules) for the readers' tests
)

tfwb_install_packages() {
  local missing=()
  for p in "${TFWB_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "tfwb setup: installing ${missing[*]}" >&2
  local sudo=()
  [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -q || echo "tfwb setup: apt-get update failed; trying the cached lists" >&2
  "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
}

tfwb_build() {
  local build_dir=$1; shift
  cmake -S "$TFWB_ROOT" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@"
  cmake --build "$build_dir" --parallel "$(nproc)"
}

TFWB_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
