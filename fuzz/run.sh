#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/CMakeLists.txt) into build-fuzz/ with clang, ASan and UBSan,
# and runs each one: first over its saved corpus fuzz/corpus/<name>/ (regressions: every saved
# input must pass), then for a fixed time with its dictionary, each input held to 2 GB of memory
# and 10 s. New inputs go to build-fuzz/corpus/<name>/, crashes to build-fuzz/crashes/. Exits 1
# when any target found a crash. docs/fuzzing.md says how to run longer.
#   fuzz/run.sh [SECONDS]          SECONDS per target (default 20; 0: the saved corpus only)
#   FUZZ_TARGETS="nrrd nifti" fuzz/run.sh 600
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-20}
build=${TFWB_FUZZ_BUILD:-$root/build-fuzz}
targets=(${FUZZ_TARGETS:-nrrd nifti metaimage dicom vtk vti slc preset_json paraview_preset gui_script})
cxx=${TFWB_FUZZ_CXX:-$(command -v clang++-14 || command -v clang++)}
cc=${TFWB_FUZZ_CC:-$(command -v clang-14 || command -v clang)}
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache); fi

cmake -S "$root" -B "$build" -DTFWB_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_C_COMPILER="$cc" -DTFWB_BUILD_TESTS=OFF -DTFWB_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null
cmake --build "$build" --parallel "$(nproc)" --target "${targets[@]/#/fuzz_}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
limits=(-rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=10)
failed=()
for name in "${targets[@]}"; do
  exe="$build/fuzz/fuzz_$name"
  saved="$root/fuzz/corpus/$name"
  found="$build/corpus/$name"
  crashes="$build/crashes"
  mkdir -p "$found" "$crashes"
  dict=()
  if [ -f "$root/fuzz/dict/$name.dict" ]; then dict=(-dict="$root/fuzz/dict/$name.dict"); fi
  echo "== fuzz_$name: $(ls "$saved" | wc -l) saved inputs"
  if ! (cd "$build" && "$exe" "${limits[@]}" "$saved"/* >"$build/$name.regression.log" 2>&1); then
    echo "fuzz_$name: a saved input fails (see $build/$name.regression.log)"; failed+=("$name"); continue
  fi
  if [ "$seconds" -gt 0 ]; then
    if ! (cd "$build" && "$exe" "${limits[@]}" "${dict[@]}" -max_total_time="$seconds" -print_final_stats=1 \
          -artifact_prefix="$crashes/$name-" "$found" "$saved" >"$build/$name.fuzz.log" 2>&1); then
      echo "fuzz_$name: crash found (see $build/$name.fuzz.log and $crashes/)"; failed+=("$name"); continue
    fi
    grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$build/$name.fuzz.log" | tr '\n' ' '; echo
  fi
done
if [ ${#failed[@]} -gt 0 ]; then echo "fuzzing failed: ${failed[*]}"; exit 1; fi
echo "fuzzing passed: ${targets[*]}"
