#pragma once
// The design gallery's picture: the shown thumbnails placed at their MDS positions
// (scene/gallery_analysis.h) snapped to a grid of cells without overlap, each labelled with its
// index (the index of the TF in what `tfwb gallery --json` writes).
//
// The grid has cols = ceil(sqrt(K)) + 1 columns and rows = ceil(K / cols) + 1 rows; the MDS
// points are scaled to span it (each axis on its own), and in index order each takes the free
// cell nearest its point (the first on a tie), so similar thumbnails end up near one another.
#include <array>
#include <cstddef>
#include <vector>

#include "render/image/image.h"

namespace tfwb {

struct GridCell {
  int col = 0, row = 0;
  bool operator==(const GridCell&) const = default;
};

struct GalleryLayout {
  int cols = 1, rows = 1;
  std::vector<GridCell> cells;  // one per shown thumbnail, all different
};

GalleryLayout grid_layout(const std::vector<std::array<double, 2>>& points);

inline constexpr int kGalleryGapPx = 8;

// The gallery image (opaque, alpha 1): a dark grey background, cells of the thumbnails' size
// (all thumbnails must share it) kGalleryGapPx apart and from the border, each thumbnail over
// black with its index in its top left corner. Throws std::invalid_argument when the counts or
// sizes differ.
RgbaImage compose_gallery(const std::vector<RgbaImage>& thumbnails, const GalleryLayout& layout);

}  // namespace tfwb
