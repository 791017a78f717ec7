#pragma once
// The reflection map as a texture (render/environment_map.h): RGB32F, bilinear, wrapping around
// the azimuth and clamped at the poles, uploaded once per map (kept while frames ask for it).
#include <memory>

#include "render/environment_map.h"
#include "render/gl/gl_objects.h"

namespace tfwb {

class EnvironmentTexture {
 public:
  // The texture of `map` (uploaded when it is not the one held; none for null).
  void update(const GlApi& gl, const std::shared_ptr<const EnvironmentMap>& map);
  GLuint id() const { return texture_.id(); }  // 0 before the first map

 private:
  std::shared_ptr<const EnvironmentMap> map_;
  GlTexture texture_;
};

}  // namespace tfwb
