#include "classify/volume.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "classify/error.h"

namespace tfwb {
namespace {

// MemAvailable from /proc/meminfo in bytes; nullopt where it cannot be read.
std::optional<std::size_t> available_memory_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::size_t kib = 0;
  std::string unit;
  while (meminfo >> key >> kib >> unit) {
    if (key == "MemAvailable:") return kib * std::size_t{1024};
  }
  return std::nullopt;
}

std::string human_bytes(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 6) bytes /= 1024.0, ++u;
  char text[64];
  std::snprintf(text, sizeof text, "%.1f %s", bytes, units[u]);
  return text;
}

}  // namespace

float ValueWindow::normalize(double value) const {
  if (std::isnan(value)) return std::numeric_limits<float>::quiet_NaN();
  if (!(hi > lo)) return 0.0f;
  const double s = (value - lo) / (hi - lo);
  return static_cast<float>(s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s));
}

void check_volume_size(const Dims& dims, ScalarType type, const std::string& source) {
  for (std::size_t axis = 0; axis < 3; ++axis)
    if (dims[axis] == 0)
      throw Error(source, "", "volume size along axis " + std::to_string(axis) + " is zero");
  std::size_t bytes = scalar_size(type);
  for (std::size_t d : dims) {
    if (bytes > std::numeric_limits<std::size_t>::max() / d)
      throw Error(source, "",
                  "volume size " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                      std::to_string(dims[2]) + " overflows the addressable byte size");
    bytes *= d;
  }
  if (const auto available = available_memory_bytes(); available && bytes > *available)
    throw Error(source, "",
                "the volume (" + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                    std::to_string(dims[2]) + " " + std::string(scalar_name(type)) + ") needs " +
                    human_bytes(static_cast<double>(bytes)) + " but only " +
                    human_bytes(static_cast<double>(*available)) +
                    " of memory is available; a part of it or a coarser copy fits: tfwb convert VOLUME OUT.nrrd "
                    "--crop X0:X1,Y0:Y1,Z0:Z1 and/or --downsample N (on a machine with the memory to read it)");
}

Volume::Volume(Dims dims, ScalarType type, Vec3d spacing_mm, Vec3d origin_mm, std::string source)
    : dims_(dims), type_(type), spacing_mm_{1.0, 1.0, 1.0}, origin_mm_(origin_mm), source_(std::move(source)) {
  check_volume_size(dims_, type_, source_);
  set_spacing_mm(spacing_mm);
  bytes_.resize(voxel_count() * scalar_size(type_));
}

void Volume::set_spacing_mm(const Vec3d& spacing) {
  for (double s : spacing)
    if (!(std::isfinite(s) && s > 0.0))
      throw std::invalid_argument("voxel spacing must be positive and finite");
  spacing_mm_ = spacing;
}

void Volume::set_value_mapping(double scale, double offset) {
  scale_ = scale;
  offset_ = offset;
  range_.reset();
}

std::span<std::byte> Volume::mutable_bytes() {
  range_.reset();
  return bytes_;
}

void Volume::retype_in_place(ScalarType type) {
  if (scalar_size(type) != scalar_size(type_)) throw std::logic_error("Volume::retype_in_place: a type of another size");
  type_ = type;
  range_.reset();
}

double Volume::value(std::size_t i) const {
  const double stored = visit_scalar(type_, [&](auto tag) -> double {
    using T = decltype(tag);
    return static_cast<double>(reinterpret_cast<const T*>(bytes_.data())[i]);
  });
  return stored * scale_ + offset_;
}

const ValueRange& Volume::range() const {
  if (range_) return *range_;
  ValueRange r;
  visit_scalar(type_, [&](auto tag) {
    using T = decltype(tag);
    const T* v = reinterpret_cast<const T*>(bytes_.data());
    const std::size_t n = voxel_count();
    bool any = false;
    T lo{}, hi{};
    for (std::size_t i = 0; i < n; ++i) {
      if constexpr (std::is_floating_point_v<T>) {
        if (!std::isfinite(v[i])) {
          ++r.nonfinite_count;
          continue;
        }
      }
      if (!any) {
        lo = hi = v[i];
        any = true;
      } else if (v[i] < lo) {
        lo = v[i];
      } else if (v[i] > hi) {
        hi = v[i];
      }
    }
    if (any) {
      const double a = static_cast<double>(lo) * scale_ + offset_;
      const double b = static_cast<double>(hi) * scale_ + offset_;
      r.min = std::min(a, b);  // a negative scale swaps them
      r.max = std::max(a, b);
    }
  });
  range_ = r;
  return *range_;
}

std::string orientation_letters(const VolumeMetadata& metadata) {
  // The letter each world axis points to when positive, and when negative.
  const char* positive = metadata.space == "LPS" ? "LPS" : metadata.space == "RAS" ? "RAS" : nullptr;
  if (!positive) return {};
  const char* negative = metadata.space == "LPS" ? "RAI" : "LPI";
  std::string letters;
  for (const Vec3d& axis : metadata.axes) {
    std::size_t major = 0;
    for (std::size_t i = 1; i < 3; ++i)
      if (std::abs(axis[i]) > std::abs(axis[major])) major = i;
    letters += axis[major] >= 0 ? positive[major] : negative[major];
  }
  return letters;
}

}  // namespace tfwb
