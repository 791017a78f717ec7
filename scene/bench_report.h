#pragma once
// What `tfwb bench render` writes: the measurements as CSV, a log-log plot of error against
// frame time (one panel per scene, one curve per mode), and a montage of the images, both drawn
// with OpenCV and written atomically.
#include <filesystem>
#include <string>
#include <vector>

#include "render/image/image.h"

namespace tfwb {

struct BenchRow {
  std::string scene;
  std::string mode;  // preclass, post, preint
  bool shading = false;
  double slices_per_voxel = 1.0;
  int slices = 0;
  double frame_ms = 0.0;  // median over `frames` frames, glFinish included
  int frames = 0;
  double table_ms = 0.0;  // pre-integration table build (preint only), not in frame_ms
  std::string filter = "trilinear";  // the reconstruction filter (classify/reconstruction_filter.h)
  double rmse = 0.0, max_abs = 0.0, psnr_db = 0.0;  // against the scene's (trilinear) reference
  double rmse_analytic = -1.0;  // against the image of the analytic field (--analytic); -1 where not measured
  double reference_ms = 0.0;  // the CPU reference of the same scene and shading
};

std::string bench_csv(const std::vector<BenchRow>& rows);

// One panel per scene (in first-appearance order): RMSE against frame time, both log scaled,
// a curve per (mode, shading) through its slice rates, labelled with the rates.
void write_error_plot(const std::filesystem::path& path, const std::vector<BenchRow>& rows);

struct MontageTile {
  std::string label;
  RgbaImage image;  // premultiplied, shown over black
};
struct MontageRow {
  std::string title;
  std::vector<MontageTile> tiles;
};
// Tiles are scaled (area averaging) to `tile_px` on their longer side when they are larger.
// PNG, or JPEG when `path` ends in .jpg.
void write_montage(const std::filesystem::path& path, const std::vector<MontageRow>& rows, int tile_px = 192);

}  // namespace tfwb
