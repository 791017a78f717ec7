#pragma once
// The slice renderer's lighting resources: as many light buffers as the last frame's model
// needed (0, 1 or 2), the light map as a texture (the image it came from kept alive to
// recognise it) and a white one for a uniform light.
#include <cstddef>
#include <memory>
#include <vector>

#include "render/frame_settings.h"
#include "render/gl/gl_objects.h"
#include "render/image/image.h"
#include "render/slicer/light_buffer.h"

namespace tfwb {

struct LightResources {
  std::vector<LightBuffer> buffers;
  std::size_t last_buffer = 0;  // the one holding the last frame's final light

  // Keeps `count` buffers of `size` texels (reallocated when either changes).
  void ensure_buffers(const GlApi& gl, std::size_t count, int size);
  // The texture of settings' light map, or the white one without (uploaded when it changes).
  GLuint light_map_for(const GlApi& gl, const GlobalLightSettings& settings);
  // The last frame's light buffer, row 0 at the top (SliceRenderer::read_light_buffer).
  RgbaImage read_last(const GlApi& gl) const;

 private:
  std::shared_ptr<const RgbaImage> light_map_image_;
  GlTexture light_map_, white_map_;
};

}  // namespace tfwb
