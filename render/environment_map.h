#pragma once
// Reflection maps (seed ch. 13): the light arriving from every direction at the volume, looked
// up by the reflected view vector, so that shading reflects an environment (a room, a studio
// light probe) at the cost of one texture read. Kept as a latitude-longitude image in world
// space (the volume's physical space, +z up as the camera's image up):
//   u = atan2(y, x) / 2 pi, wrapped into [0, 1) (column 0 looks along +x, u grows toward +y),
//   v = acos(z) / pi (row 0 looks straight up, +z; the last row down, -z),
// sampled bilinearly between pixel centres, wrapping in u and clamped in v, as GL_LINEAR with
// GL_REPEAT / GL_CLAMP_TO_EDGE samples it: the renderer and the reference read the same function.
#include <glm/glm.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "render/image/image.h"

namespace tfwb {

struct EnvironmentMap {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;  // width * height * 3, row 0 at +z, linear

  // The radiance arriving from world direction `direction` (need not be unit; not zero).
  glm::dvec3 radiance(const glm::dvec3& direction) const;
};

// The map of an image file: a PNG (8 or 16 bits) or a PFM (float, for light probes beyond 1),
// values as stored (linear, no gamma). Its layout is read from its shape:
//   2:1  a latitude-longitude image;
//   4:3  a cube map as a horizontal cross, faces square (environment_map.cpp says which is where).
// A cube map is resampled into a latitude-longitude image of 4 x 2 faces' width. Throws
// tfwb::Error naming the file for a file that cannot be read or a shape that is none of those.
EnvironmentMap read_environment_map(const std::filesystem::path& path);

// The map of an image already read (`source` names it in errors), as read_environment_map.
EnvironmentMap environment_map_from_image(const RgbaImage& image, const std::string& source);

}  // namespace tfwb
