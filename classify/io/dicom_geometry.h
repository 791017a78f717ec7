#pragma once
// The geometry of a DICOM series, from the slices' ImagePositionPatient, ImageOrientationPatient
// and PixelSpacing alone (no pixels, no files): the order of the slices along their normal, the
// slice spacing from their positions, whether the rows are tilted against the stacking direction
// (gantry tilt) or the gaps are uneven, and where slices seem to be missing. From it, the regular
// grid the series is read onto: the slices themselves when they are equidistant and untilted,
// else a grid along the slice normal that resample_onto_grid fills. Everything in patient LPS mm.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "classify/volume.h"

namespace tfwb {

struct DicomSliceGeometry {
  Vec3d position{};      // ImagePositionPatient: the centre of the first transmitted voxel
  Vec3d row{};           // ImageOrientationPatient[0..2]: direction of increasing column index (x)
  Vec3d column{};        // ImageOrientationPatient[3..5]: direction of increasing row index (y)
  double spacing_x = 0;  // PixelSpacing[1]: between columns
  double spacing_y = 0;  // PixelSpacing[0]: between rows
};

// The regular grid a series is read onto.
struct DicomGrid {
  Vec3d origin{};                        // world position of voxel (0, 0, 0)
  std::array<Vec3d, 3> axes{};           // row, column, normal = row x column
  Vec3d spacing{};                       // x, y from PixelSpacing; z along the normal
  std::size_t slices = 0;                // voxels along z
  std::vector<std::size_t> order;        // order[k] = the input slice at sorted place k
  std::vector<double> depth;             // sorted slices' positions along the normal, ascending
  bool resample = false;                 // false: the sorted slices are the grid's z slices
  bool tilted = false;                   // rows not perpendicular to the stacking direction
  bool uneven = false;                   // gaps differ by more than the tolerance
  double tilt_degrees = 0;               // angle between the stacking direction and the normal
  std::vector<std::string> notes;        // what was found and done, one sentence each
};

// Orders and checks the slices of one series. `names[i]` names slice i in messages. Throws
// Error(`source`, ...) when the slices disagree on orientation or pixel spacing, when two share a
// position, or when a direction is not a unit vector or the rows are not perpendicular to the
// columns.
DicomGrid plan_dicom_grid(const std::vector<DicomSliceGeometry>& slices, const std::vector<std::string>& names,
                          const std::string& source);

// Computes the grid's slices (nx x ny values each, x fastest), handing each to `plane(k, values)`
// in ascending k, from the sorted input slices:
// `slice(k, values)` puts sorted slice k's nx * ny values into `values` (each is asked for about
// twice, so no more than two slices are held). A grid voxel's value is interpolated
// linearly along the normal between the two slices around it and bilinearly within each, at the
// voxel's own patient position; voxels outside either of the two slices get `background`.
void resample_onto_grid(const DicomGrid& grid, const std::vector<DicomSliceGeometry>& sorted, std::size_t nx,
                        std::size_t ny, const std::function<void(std::size_t, std::vector<double>&)>& slice,
                        const std::function<void(std::size_t, const std::vector<double>&)>& plane, double background);

}  // namespace tfwb
