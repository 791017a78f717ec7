#include "classify/io/dicom_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "classify/error.h"
#include "classify/io/dicom_geometry.h"
#include "classify/io/dicom_pixels.h"
#include "classify/io/dicom_series.h"

namespace tfwb {
namespace {

// Every file of the series must be an image of the same size and pixel layout as the first.
void check_alike(const DicomSeries& series) {
  const DicomFileHeader& first = series.files[0];
  dicom_stored_type(first);
  for (const DicomFileHeader& f : series.files) {
    if (f.frames != 1)
      throw Error(f.path, "NumberOfFrames",
                  "a multi-frame image (" + std::to_string(f.frames) + " frames); tfwb reads series of single-frame images");
    if (f.rows != first.rows || f.columns != first.columns)
      throw Error(f.path, "Rows", "the image is " + std::to_string(f.columns) + " x " + std::to_string(f.rows) + " but " +
                                      first.name + " of the same series is " + std::to_string(first.columns) + " x " +
                                      std::to_string(first.rows));
    if (f.bits_allocated != first.bits_allocated || f.bits_stored != first.bits_stored ||
        f.pixel_representation != first.pixel_representation || f.photometric != first.photometric)
      throw Error(f.path, "BitsStored", "the pixel type differs from " + first.name + "'s in the same series");
    // Uncompressed pixels are in the file as they are: a file too small for what its header
    // declares is refused before the volume is allocated.
    const bool uncompressed = f.transfer_syntax.empty() || f.transfer_syntax == "1.2.840.10008.1.2" ||
                              f.transfer_syntax == "1.2.840.10008.1.2.1" || f.transfer_syntax == "1.2.840.10008.1.2.2";
    const double needed = double(f.rows) * double(f.columns) * double(f.bits_allocated / 8);
    std::error_code ec;
    const auto size = std::filesystem::file_size(f.path, ec);
    if (uncompressed && !ec && needed > double(size))
      throw Error(f.path, "PixelData", "the file is " + std::to_string(size) + " bytes, too small for its " +
                                           std::to_string(f.columns) + " x " + std::to_string(f.rows) + " pixels of " +
                                           std::to_string(f.bits_allocated) + " bits");
  }
}

std::vector<DicomSliceGeometry> geometries(const DicomSeries& series, std::vector<std::string>& names,
                                           std::vector<std::string>& notes) {
  std::vector<DicomSliceGeometry> out;
  for (const DicomFileHeader& f : series.files) {
    names.push_back(f.name);
    if (f.geometry) {
      out.push_back(*f.geometry);
    } else if (series.files.size() == 1) {
      out.push_back({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1.0, 1.0});
      notes.push_back(f.name + " has no ImagePositionPatient, ImageOrientationPatient or PixelSpacing: placed at the "
                               "origin with 1 mm pixels");
    } else {
      throw Error(f.path, "ImagePositionPatient",
                  "the slice has no position, orientation or pixel spacing, so it cannot be placed in its series");
    }
  }
  return out;
}

// The smallest tfwb integer type holding [lo, hi], or F32 when none does.
ScalarType integer_type_for(double lo, double hi) {
  for (ScalarType t : {ScalarType::U8, ScalarType::I8, ScalarType::U16, ScalarType::I16, ScalarType::U32, ScalarType::I32}) {
    const bool fits = visit_scalar(t, [&](auto tag) {
      using T = decltype(tag);
      return lo >= double(std::numeric_limits<T>::lowest()) && hi <= double(std::numeric_limits<T>::max());
    });
    if (fits) return t;
  }
  return ScalarType::F32;
}

// A copy of `source` whose voxels are value(i) in `type` (rounded for integer types).
template <class Value>
Volume with_values(const Volume& source, ScalarType type, Value value) {
  Volume out(source.dims(), type);
  visit_scalar(type, [&](auto tag) {
    using T = decltype(tag);
    std::span<T> dst = out.mutable_voxels<T>();
    for (std::size_t i = 0; i < dst.size(); ++i) {
      const double v = value(i);
      dst[i] = std::is_floating_point_v<T> ? static_cast<T>(v) : static_cast<T>(std::lround(v));
    }
  });
  return out;
}

// Stored values -> data values. Returns the volume in the type that holds them exactly.
Volume apply_rescale(Volume stack, const DicomSeries& series, std::vector<std::string>& notes) {
  const DicomFileHeader& first = series.files[0];
  const bool uniform = std::all_of(series.files.begin(), series.files.end(), [&](const DicomFileHeader& f) {
    return f.slope == first.slope && f.intercept == first.intercept;
  });
  const std::size_t per_slice = stack.dims()[0] * stack.dims()[1];
  if (!uniform) {
    notes.push_back("the rescale slope and intercept differ between slices; data values are kept as f32");
    return with_values(stack, ScalarType::F32, [&](std::size_t i) {
      const DicomFileHeader& f = series.files[i / per_slice];
      return stack.value(i) * f.slope + f.intercept;
    });
  }
  if (first.slope == 1.0 && first.intercept == 0.0) return stack;
  const bool integral = std::floor(first.slope) == first.slope && std::floor(first.intercept) == first.intercept;
  if (!integral) {
    stack.set_value_mapping(first.slope, first.intercept);  // exact: data = stored * slope + intercept
    return stack;
  }
  const ValueRange stored = stack.range();
  const double a = stored.min * first.slope + first.intercept, b = stored.max * first.slope + first.intercept;
  const ScalarType type = integer_type_for(std::min(a, b), std::max(a, b));
  // Whole slope and intercept: the data values are whole numbers, computed exactly in 64 bits.
  const auto slope = static_cast<std::int64_t>(first.slope), intercept = static_cast<std::int64_t>(first.intercept);
  if (scalar_size(type) == scalar_size(stack.type())) {
    // The common CT case (u16 stored, i16 data): rewritten in place, voxel by voxel, so that
    // loading holds one volume, not two.
    visit_scalar(stack.type(), [&](auto stored_tag) {
      using S = decltype(stored_tag);
      visit_scalar(type, [&](auto data_tag) {
        using T = decltype(data_tag);
        if constexpr (sizeof(T) == sizeof(S)) {
          std::byte* bytes = stack.mutable_bytes().data();
          for (std::size_t i = 0; i < stack.voxel_count(); ++i) {
            S s;
            std::memcpy(&s, bytes + i * sizeof(S), sizeof(S));
            const T t = static_cast<T>(static_cast<std::int64_t>(s) * slope + intercept);
            std::memcpy(bytes + i * sizeof(T), &t, sizeof(T));
          }
        }
      });
    });
    stack.retype_in_place(type);
    return stack;
  }
  Volume out(stack.dims(), type);
  visit_scalar(stack.type(), [&](auto stored_tag) {
    const auto src = stack.voxels<decltype(stored_tag)>();
    visit_scalar(type, [&](auto data_tag) {
      using T = decltype(data_tag);
      const std::span<T> dst = out.mutable_voxels<T>();
      for (std::size_t i = 0; i < dst.size(); ++i) dst[i] = static_cast<T>(static_cast<std::int64_t>(src[i]) * slope + intercept);
    });
  });
  return out;
}

Volume resample(const Volume& stack, const DicomGrid& grid, const std::vector<DicomSliceGeometry>& sorted,
                double background) {
  const std::size_t nx = stack.dims()[0], ny = stack.dims()[1];
  Volume out({nx, ny, grid.slices}, stack.type());
  out.set_value_mapping(stack.scale(), stack.offset());
  const double scale = stack.scale(), offset = stack.offset();
  const auto slice = [&](std::size_t k, std::vector<double>& values) {
    values.resize(nx * ny);
    for (std::size_t i = 0; i < nx * ny; ++i) values[i] = (stack.value(i + k * nx * ny) - offset) / scale;
  };
  visit_scalar(out.type(), [&](auto tag) {
    using T = decltype(tag);
    std::span<T> dst = out.mutable_voxels<T>();
    const double stored_background = (background - offset) / scale;
    resample_onto_grid(grid, sorted, nx, ny, slice, [&](std::size_t k, const std::vector<double>& plane) {
      for (std::size_t i = 0; i < plane.size(); ++i)
        dst[i + k * nx * ny] = std::is_floating_point_v<T> ? static_cast<T>(plane[i]) : static_cast<T>(std::lround(plane[i]));
    }, stored_background);
  });
  return out;
}

void fill_metadata(Volume& volume, const DicomSeries& series, const DicomGrid& grid, std::vector<std::string> notes) {
  const DicomFileHeader& first = series.files[0];
  VolumeMetadata& m = volume.mutable_metadata();
  m.space = "LPS";
  m.axes = grid.axes;
  m.units = first.rescale_type.empty() && first.modality == "CT" ? std::string("HU") : first.rescale_type;
  if (first.window_center && first.window_width && *first.window_width > 0) {
    double centre = *first.window_center;
    if (first.photometric == "MONOCHROME1")  // the window was given for the values before inversion
      centre = first.slope * double(dicom_stored_max(first) + dicom_stored_min(first)) + 2 * first.intercept - centre;
    m.suggested_window = ValueWindow{centre - *first.window_width / 2, centre + *first.window_width / 2};
  }
  if (first.photometric == "MONOCHROME1")
    notes.push_back("MONOCHROME1 (low values bright): values inverted so that higher is brighter");
  m.notes = std::move(notes);
  volume.set_spacing_mm(grid.spacing);
  volume.set_origin_mm(grid.origin);
}

}  // namespace

Volume read_dicom(const std::string& path, const ReadOptions& options) {
  DicomScan scan = scan_dicom(path);
  const DicomSeries& series = choose_series(scan, options.series, path);
  check_alike(series);
  std::vector<std::string> notes = scan.notes;
  std::vector<std::string> names;
  const std::vector<DicomSliceGeometry> slices = geometries(series, names, notes);
  const DicomGrid grid = plan_dicom_grid(slices, names, path);
  notes.insert(notes.end(), grid.notes.begin(), grid.notes.end());

  const DicomFileHeader& first = series.files[0];
  const Dims dims{first.columns, first.rows, series.files.size()};
  const ScalarType stored = dicom_stored_type(first);
  check_volume_size(dims, stored, path);
  Volume stack(dims, stored);
  const std::size_t slice_bytes = dims[0] * dims[1] * scalar_size(stored);
  std::vector<DicomSliceGeometry> sorted;
  DicomSeries ordered = series;
  for (std::size_t k = 0; k < grid.order.size(); ++k) {
    ordered.files[k] = series.files[grid.order[k]];
    sorted.push_back(slices[grid.order[k]]);
  }
  const std::size_t decoded = grid.order.size();
  decode_dicom_pixels(std::span(ordered.files).first(decoded), stack.mutable_bytes().subspan(0, slice_bytes * decoded),
                      [&](std::size_t done) {
                        if (options.progress) options.progress(0.9 * double(done) / double(decoded));
                      });
  Volume data = apply_rescale(std::move(stack), ordered, notes);
  if (grid.resample) {
    const double background = first.padding_value ? *first.padding_value * first.slope + first.intercept : data.range().min;
    data = resample(data, grid, sorted, background);
  }
  fill_metadata(data, ordered, grid, std::move(notes));
  data.set_source(path);
  if (options.progress) options.progress(1.0);
  return data;
}

}  // namespace tfwb
