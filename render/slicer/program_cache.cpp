// The slice renderer's programs (render/slicer/program_cache.h).
#include "render/slicer/program_cache.h"

#include "render/gl/shader_program.h"
#include "render/slicer/frame_uniforms.h"
#include "render/slicer/shader_switches.h"
#include "render/slicer/texture_units.h"

namespace tfwb {

const GlProgram& ProgramCache::get(const std::vector<std::string>& defines, const std::string& fragment) {
  std::string key = fragment + ":";
  for (const auto& d : defines) key += d + ";";
  auto it = programs_.find(key);
  if (it == programs_.end()) {
    // The texture units, the switches' values and the frame's uniform block, declared once in C++.
    static const std::string prelude = texture_unit_defines() + shader_switch_values() + frame_uniforms_glsl();
    it = programs_.emplace(key, build_program(*gl_, "slice.vert.glsl", fragment, defines, prelude)).first;
  }
  return it->second;
}

}  // namespace tfwb
