// `tfwb bench render`: what it writes (CSV, plot, montage) and that its numbers are the real
// errors (they fall with the slice rate, PSNR matches RMSE). Timings are not asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "render/image/image_io.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

using Row = std::map<std::string, std::string>;

std::vector<Row> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<Row> rows;
  auto split = [](const std::string& text) {
    std::vector<std::string> items;
    std::stringstream s(text);
    std::string item;
    while (std::getline(s, item, ',')) items.push_back(item);
    if (!text.empty() && text.back() == ',') items.emplace_back();  // an empty last field
    return items;
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    const auto items = split(line);
    EXPECT_EQ(items.size(), header.size()) << line;
    Row row;
    for (std::size_t i = 0; i < header.size() && i < items.size(); ++i) row[header[i]] = items[i];
    rows.push_back(row);
  }
  return rows;
}

double number(const Row& row, const std::string& column) { return std::stod(row.at(column)); }

TEST(BenchRenderCli, MeasuresEveryModeAndRateAndWritesCsvPlotAndMontage) {
  test::TempDir dir;
  const auto r = test::run_command(test::tfwb_exe() +
                                   " bench render --scenes legendre-1 --modes preclass,post,preint --shading off"
                                   " --rates 0.5,2 --frames 1 --size 32x32 -o " +
                                   dir.path().string() + " 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = read_csv(dir / "render_bench.csv");
  ASSERT_EQ(rows.size(), 6u) << "3 modes x 2 rates";
  std::map<std::string, std::map<double, double>> rmse;
  for (const Row& row : rows) {
    EXPECT_EQ(row.at("scene"), "legendre-1");
    EXPECT_EQ(row.at("shading"), "0");
    EXPECT_GT(number(row, "frame_ms_median"), 0.0);
    EXPECT_GT(number(row, "reference_ms"), 0.0);
    EXPECT_GT(number(row, "slices"), 0.0);
    EXPECT_GE(number(row, "max_abs"), number(row, "rmse"));
    EXPECT_NEAR(number(row, "psnr_db"), 20.0 * std::log10(1.0 / number(row, "rmse")), 0.01);
    if (row.at("mode") == "preint") {
      EXPECT_GT(number(row, "table_ms"), 0.0);
    }
    rmse[row.at("mode")][number(row, "slices_per_voxel")] = number(row, "rmse");
  }
  // Post-classification and pre-integration converge with the slice rate; pre-classification
  // keeps its classification error (seed Fig. 21.5: it is the worst of the three).
  EXPECT_LT(rmse["post"][2.0], 0.5 * rmse["post"][0.5]);
  EXPECT_LT(rmse["preint"][2.0], 0.5 * rmse["preint"][0.5]);
  EXPECT_GT(rmse["preclass"][2.0], rmse["post"][2.0]);
  EXPECT_LT(rmse["preint"][0.5], rmse["post"][0.5]) << "pre-integration wins at a low rate on a random TF";

  const RgbaImage plot = read_png(dir / "render_bench_plot.png");
  EXPECT_EQ(plot.width, 560);
  EXPECT_EQ(plot.height, 420);
  // The montage: the reference, then each mode at 1 slice per voxel if measured (not here) and
  // at the lowest rate: 1 + 3 tiles of 32 pixels.
  const cv::Mat montage = cv::imread((dir / "render_bench_montage.jpg").string());
  EXPECT_EQ(montage.cols, 4 * 32);
  EXPECT_EQ(montage.rows, 24 + 32);
}

// Per filter, the error against the analytic field's image next to the trilinear reference's:
// the B-spline reconstructs the Marschner-Lobb signal nearer the truth than trilinear does.
TEST(BenchRenderCli, FiltersAreMeasuredAgainstTheAnalyticField) {
  test::TempDir dir;
  const auto r = test::run_command(test::tfwb_exe() +
                                   " bench render --scenes ml --modes post --shading off --filters trilinear,bspline"
                                   " --analytic --rates 4 --frames 1 --size 32x32 -o " + dir.path().string() + " 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = read_csv(dir / "render_bench.csv");
  ASSERT_EQ(rows.size(), 2u) << "2 filters x 1 rate";
  std::map<std::string, double> analytic, reference;
  for (const Row& row : rows) {
    analytic[row.at("filter")] = number(row, "rmse_analytic");
    reference[row.at("filter")] = number(row, "rmse");
  }
  std::printf("  vs analytic: trilinear %.3g, bspline %.3g; vs the trilinear reference: %.3g, %.3g\n", analytic["trilinear"],
              analytic["bspline"], reference["trilinear"], reference["bspline"]);
  EXPECT_GT(analytic["trilinear"], 0.0);
  EXPECT_LT(analytic["bspline"], 0.8 * analytic["trilinear"]);
  // Trilinear frames converge to the trilinear reference; the B-spline's to another image.
  EXPECT_LT(reference["trilinear"], analytic["trilinear"]);
  EXPECT_GT(reference["bspline"], reference["trilinear"]);
}

TEST(BenchRenderCli, BadOptionsFailWithAReasonAndWriteNothing) {
  test::TempDir dir;
  for (const std::string bad : {"--scenes legendre-1,nowhere", "--modes mip", "--rates 0,1", "--rates 1,,2", "--shading maybe",
                                "--frames 0", "--size 0x3", "--filters sinc", "--reference-tolerance -1"}) {
    const auto out = dir / "out";
    const std::string scene = bad.starts_with("--scenes") ? "" : "--scenes legendre-1 ";
    const auto r = test::run_command(test::tfwb_exe() + " bench render " + scene + bad + " -o " + out.string() + " 2>&1");
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_NE(r.output.find("error"), std::string::npos) << bad << ": " << r.output;
    EXPECT_FALSE(std::filesystem::exists(out / "render_bench.csv")) << bad;
  }
}

}  // namespace
}  // namespace tfwb
