#pragma once
// The GLSL sources of render/shaders/, embedded into the library at build time.
#include <string_view>

namespace tfwb {

// The text of render/shaders/<name> (for example "slice.frag.glsl"); throws std::logic_error for an
// unknown name (a programming error, never user input).
std::string_view shader_source(std::string_view name);

}  // namespace tfwb
