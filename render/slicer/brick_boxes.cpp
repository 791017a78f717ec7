#include "render/slicer/brick_boxes.h"

#include <stdexcept>

namespace tfwb {

std::vector<Box> visible_boxes(const BrickRanges& bricks, const std::vector<std::uint8_t>& visible,
                               const glm::dvec3& spacing_mm) {
  if (visible.size() != bricks.brick_count()) throw std::invalid_argument("visible_boxes: one flag per brick is needed");
  const std::size_t nx = bricks.bricks[0], ny = bricks.bricks[1], nz = bricks.bricks[2];
  std::vector<std::uint8_t> open(visible);  // visible and not yet in a box
  auto is_open = [&](std::size_t x, std::size_t y, std::size_t z) { return open[bricks.brick_index(x, y, z)] != 0; };
  const glm::dvec3 extent{bricks.volume_dims[0] * spacing_mm.x, bricks.volume_dims[1] * spacing_mm.y,
                          bricks.volume_dims[2] * spacing_mm.z};
  std::vector<Box> boxes;
  for (std::size_t z = 0; z < nz; ++z)
    for (std::size_t y = 0; y < ny; ++y)
      for (std::size_t x = 0; x < nx; ++x) {
        if (!is_open(x, y, z)) continue;
        std::size_t x1 = x + 1, y1 = y + 1, z1 = z + 1;  // exclusive ends
        while (x1 < nx && is_open(x1, y, z)) ++x1;
        auto row_open = [&](std::size_t yy, std::size_t zz) {
          for (std::size_t xx = x; xx < x1; ++xx)
            if (!is_open(xx, yy, zz)) return false;
          return true;
        };
        while (y1 < ny && row_open(y1, z)) ++y1;
        auto layer_open = [&](std::size_t zz) {
          for (std::size_t yy = y; yy < y1; ++yy)
            if (!row_open(yy, zz)) return false;
          return true;
        };
        while (z1 < nz && layer_open(z1)) ++z1;
        for (std::size_t zz = z; zz < z1; ++zz)
          for (std::size_t yy = y; yy < y1; ++yy)
            for (std::size_t xx = x; xx < x1; ++xx) open[bricks.brick_index(xx, yy, zz)] = 0;
        const auto first = bricks.first_voxel(x, y, z), end = bricks.end_voxel(x1 - 1, y1 - 1, z1 - 1);
        const glm::dvec3 lo{first[0] * spacing_mm.x, first[1] * spacing_mm.y, first[2] * spacing_mm.z};
        const glm::dvec3 hi{end[0] * spacing_mm.x, end[1] * spacing_mm.y, end[2] * spacing_mm.z};
        boxes.push_back({lo - 0.5 * extent, hi - 0.5 * extent});
      }
  return boxes;
}

std::vector<Box> cropped_boxes(const std::vector<Box>& boxes, const glm::dvec3& lo, const glm::dvec3& hi) {
  std::vector<Box> kept;
  for (const Box& b : boxes) {
    const Box c{glm::max(b.lo, lo), glm::min(b.hi, hi)};
    if (c.lo.x < c.hi.x && c.lo.y < c.hi.y && c.lo.z < c.hi.z) kept.push_back(c);
  }
  return kept;
}

}  // namespace tfwb
