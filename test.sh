#!/usr/bin/env bash
# Installs what is missing, builds Release, and runs every test with ctest.
#   ./test.sh          normal build in build/
#   ./test.sh --asan   the same tests under AddressSanitizer + UBSan, in build-asan/
set -euo pipefail
source "$(dirname "$0")/scripts/setup.sh"
tfwb_install_packages

build_dir="$TFWB_ROOT/build"
cmake_args=()
if [ "${1:-}" = "--asan" ]; then
  build_dir="$TFWB_ROOT/build-asan"
  cmake_args=(-DTFWB_SANITIZE=ON -DTFWB_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo)
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  shift
fi
tfwb_build "$build_dir" "${cmake_args[@]}"
cd "$build_dir"
exec ctest --output-on-failure --parallel "$(nproc)" "$@"
