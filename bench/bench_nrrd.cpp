// NRRD load speed: a 256^3 u8 raw file against reading the same bytes with one fread (the I/O
// bound), plus gzip and ascii for scale. The file sits in the page cache after the first run,
// so this measures the reader's own cost on top of a memory copy from the cache.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <vector>

#include "classify/io/nrrd_reader.h"
#include "classify/io/nrrd_writer.h"
#include "classify/io/volume_io.h"

namespace {

namespace fs = std::filesystem;
using tfwb::NrrdWriteOptions;

const fs::path& bench_folder() {
  static const fs::path folder = [] {
    fs::path p = fs::temp_directory_path() / ("tfwb-bench-nrrd-" + std::to_string(std::random_device{}()));
    fs::create_directories(p);
    return p;
  }();
  return folder;
}

std::string bench_file(std::size_t n, NrrdWriteOptions::Encoding encoding, const char* name) {
  const fs::path path = bench_folder() / name;
  if (!fs::exists(path)) {
    tfwb::Volume v({n, n, n}, tfwb::ScalarType::U8);
    auto bytes = v.mutable_bytes();
    std::mt19937 rng(7);
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::byte>((i / 97 + rng() % 8) & 0xff);
    tfwb::write_nrrd(v, path.string(), {encoding, false});
  }
  return path.string();
}

void BM_ReadNrrdRawU8_256(benchmark::State& state) {
  const std::string path = bench_file(256, NrrdWriteOptions::Encoding::Raw, "raw256.nrrd");
  for (auto _ : state) benchmark::DoNotOptimize(tfwb::read_nrrd(path).bytes().data());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * 256 * 256 * 256);
}

// The bound: the same file read with one fread into a buffer of the data's size.
void BM_FreadSameFile_256(benchmark::State& state) {
  const std::string path = bench_file(256, NrrdWriteOptions::Encoding::Raw, "raw256.nrrd");
  const std::size_t size = fs::file_size(path);
  for (auto _ : state) {
    std::vector<char> buffer(size);
    std::FILE* f = std::fopen(path.c_str(), "rb");
    benchmark::DoNotOptimize(std::fread(buffer.data(), 1, size, f));
    std::fclose(f);
    benchmark::DoNotOptimize(buffer.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(size));
}

void BM_ReadNrrdGzipU8_256(benchmark::State& state) {
  const std::string path = bench_file(256, NrrdWriteOptions::Encoding::Gzip, "gzip256.nrrd");
  for (auto _ : state) benchmark::DoNotOptimize(tfwb::read_nrrd(path).bytes().data());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * 256 * 256 * 256);
}

void BM_ReadNrrdAsciiU8_128(benchmark::State& state) {
  const std::string path = bench_file(128, NrrdWriteOptions::Encoding::Ascii, "ascii128.nrrd");
  for (auto _ : state) benchmark::DoNotOptimize(tfwb::read_nrrd(path).bytes().data());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * 128 * 128 * 128);
}

void cleanup() {
  std::error_code ec;
  fs::remove_all(bench_folder(), ec);
}

}  // namespace

BENCHMARK(BM_ReadNrrdRawU8_256)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);
BENCHMARK(BM_FreadSameFile_256)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);
BENCHMARK(BM_ReadNrrdGzipU8_256)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true);
BENCHMARK(BM_ReadNrrdAsciiU8_128)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  cleanup();
  return 0;
}
