#!/usr/bin/env bash
# Installs what is missing, builds Release, and runs every test with ctest.
#   ./test.sh          normal build in build/
#   ./test.sh --asan   the same tests under AddressSanitizer + UBSan, in build-asan/
# Then, where clang is installed (and not with --asan), fuzz/run.sh: each libFuzzer target over its
# saved corpus and for TFWB_FUZZ_SECONDS each (default 20; "off" skips it), in build-fuzz/.
set -euo pipefail
source "$(dirname "$0")/scripts/setup.sh"
tfwb_install_packages

build_dir="$TFWB_ROOT/build"
cmake_args=()
asan=""
if [ "${1:-}" = "--asan" ]; then
  asan=1
  build_dir="$TFWB_ROOT/build-asan"
  cmake_args=(-DTFWB_SANITIZE=ON -DTFWB_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo)
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  shift
fi
tfwb_build "$build_dir" "${cmake_args[@]}"
cd "$build_dir"
ctest --output-on-failure --parallel "$(nproc)" "$@"
fuzz_seconds=${TFWB_FUZZ_SECONDS:-20}
if [ -z "$asan" ] && [ "$fuzz_seconds" != "off" ] && { command -v clang++-14 || command -v clang++; } >/dev/null; then
  "$TFWB_ROOT/fuzz/run.sh" "$fuzz_seconds"
fi
