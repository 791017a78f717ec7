#pragma once
// The GLSL sources of render/slicer/shaders/, embedded into the library at build time: each
// *.glsl by its file name, and each program that a NAME.parts file stitches from its parts by NAME.
#include <string_view>

namespace tfwb {

// The text of render/slicer/shaders/<name> (for example "slice.vert.glsl" or "slice_eye.frag");
// throws std::logic_error for an unknown name (a programming error, never user input).
std::string_view shader_source(std::string_view name);

}  // namespace tfwb
