// The slice renderer's programs (render/slicer/program_cache.h).
#include "render/slicer/program_cache.h"

#include "render/gl/shader_program.h"

namespace tfwb {

const GlProgram& ProgramCache::get(const std::vector<std::string>& defines, const std::string& fragment) {
  std::string key = fragment + ":";
  for (const auto& d : defines) key += d + ";";
  auto it = programs_.find(key);
  if (it == programs_.end()) it = programs_.emplace(key, build_program(*gl_, "slice.vert.glsl", fragment, defines)).first;
  return it->second;
}

}  // namespace tfwb
