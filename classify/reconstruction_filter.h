#pragma once
// How the renderers reconstruct the continuous field s(p) between voxel centres (seed ch. 18),
// declared once for the command line, presets, the GUI and the renderers:
//   trilinear    the texture's own GL_LINEAR (one fetch); its normals are faceted per cell
//   bspline      the cubic B-spline of prefiltered coefficients (classify/analysis/bspline_prefilter.h),
//                which interpolates the voxels and is C2: 8 trilinear fetches of the coefficients
//                (Sigg and Hadwiger, GPU Gems 2 ch. 20), the gradient 24 more from the spline's
//                own derivative
//   catmull-rom  the interpolating cubic Catmull-Rom spline of the voxels (C1), 64 voxel reads,
//                value and derivative from the same weights
// Both cubics read the voxels beyond the edges as the edge voxels (clamp to edge, as the
// trilinear texture does).
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace tfwb {

enum class ReconstructionFilter { Trilinear, BSpline, CatmullRom };

struct ReconstructionFilterInfo {
  ReconstructionFilter filter;
  const char* name;   // command line, preset and script word
  const char* label;  // GUI
};

inline constexpr std::array kReconstructionFilters{
    ReconstructionFilterInfo{ReconstructionFilter::Trilinear, "trilinear", "trilinear"},
    ReconstructionFilterInfo{ReconstructionFilter::BSpline, "bspline", "cubic B-spline"},
    ReconstructionFilterInfo{ReconstructionFilter::CatmullRom, "catmull-rom", "Catmull-Rom"},
};

constexpr const ReconstructionFilterInfo& filter_info(ReconstructionFilter filter) {
  return kReconstructionFilters[static_cast<std::size_t>(filter)];
}
constexpr const char* filter_name(ReconstructionFilter filter) { return filter_info(filter).name; }
constexpr bool is_cubic(ReconstructionFilter filter) { return filter != ReconstructionFilter::Trilinear; }

constexpr bool filters_in_order() {
  for (std::size_t i = 0; i < kReconstructionFilters.size(); ++i)
    if (static_cast<std::size_t>(kReconstructionFilters[i].filter) != i) return false;
  return true;
}
static_assert(filters_in_order(), "kReconstructionFilters lists every filter once, in the enum's order");

// The names in the table's order.
inline constexpr std::array<const char*, kReconstructionFilters.size()> kReconstructionFilterNames = [] {
  std::array<const char*, kReconstructionFilters.size()> names{};
  for (std::size_t i = 0; i < kReconstructionFilters.size(); ++i) names[i] = kReconstructionFilters[i].name;
  return names;
}();

inline std::optional<ReconstructionFilter> parse_filter(std::string_view name) {
  for (const ReconstructionFilterInfo& f : kReconstructionFilters)
    if (name == f.name) return f.filter;
  return std::nullopt;
}

// "trilinear | bspline | catmull-rom" with separator " | ".
inline std::string filter_list(std::string_view separator) {
  std::string text;
  for (const ReconstructionFilterInfo& f : kReconstructionFilters)
    text += (text.empty() ? "" : std::string(separator)) + f.name;
  return text;
}

}  // namespace tfwb
