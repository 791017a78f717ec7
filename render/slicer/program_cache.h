#pragma once
// The slice renderer's programs, built on first use per fragment shader and list of defines
// and kept for the renderer's life; every one declares the texture units (texture_units.h), the
// switches' values (shader_switches.h) and the FrameUniforms block (frame_uniforms.h).
#include <map>
#include <string>
#include <vector>

#include "render/gl/gl_objects.h"

namespace tfwb {

class ProgramCache {
 public:
  explicit ProgramCache(const GlApi& gl) : gl_(&gl) {}
  const GlProgram& get(const std::vector<std::string>& defines, const std::string& fragment);

 private:
  const GlApi* gl_;
  std::map<std::string, GlProgram> programs_;
};

}  // namespace tfwb
