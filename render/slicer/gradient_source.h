#pragma once
// Where the gradients that shading, 2D TFs and iso read come from: the gradient texture (8 bytes
// per voxel, RGBA16_SNORM, render/slicer/scene_data.h GradientVolume) or the shaders' own
// differences of the scalar texture (ShaderGradients: no memory, six more texture reads per
// gradient). `auto` takes the texture up to kShaderGradientVoxels voxels (a 128 MiB texture at
// 256^3) and the shader above: a 512^3 volume's texture would be 1 GiB, a 1024 x 1024 x 512
// one's 4 GiB, more than the 16-bit scalar texture (2 bytes per voxel) four times over.
// The names are declared once here for the command line, the summary and the tests.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "classify/volume.h"

namespace tfwb {

enum class GradientSource { Auto, Texture, Shader };

struct GradientSourceInfo {
  GradientSource source;
  const char* name;
};
inline constexpr std::array kGradientSources{GradientSourceInfo{GradientSource::Auto, "auto"},
                                             GradientSourceInfo{GradientSource::Texture, "texture"},
                                             GradientSourceInfo{GradientSource::Shader, "shader"}};

// Above this many voxels `auto` computes gradients in the shader: 256^3.
inline constexpr std::size_t kShaderGradientVoxels = std::size_t{256} * 256 * 256;

inline const char* gradient_source_name(GradientSource source) {
  for (const GradientSourceInfo& s : kGradientSources)
    if (s.source == source) return s.name;
  return "?";
}
inline std::optional<GradientSource> parse_gradient_source(std::string_view name) {
  for (const GradientSourceInfo& s : kGradientSources)
    if (name == s.name) return s.source;
  return std::nullopt;
}
// "auto | texture | shader"
inline std::string gradient_source_list(std::string_view separator) {
  std::string text;
  for (const GradientSourceInfo& s : kGradientSources) text += (text.empty() ? "" : std::string(separator)) + s.name;
  return text;
}

// Whether a volume of `dims` gets shader gradients: `auto` resolved by its voxel count.
inline bool uses_shader_gradients(GradientSource source, const Dims& dims) {
  if (source != GradientSource::Auto) return source == GradientSource::Shader;
  return dims[0] * dims[1] * dims[2] > kShaderGradientVoxels;
}

}  // namespace tfwb
