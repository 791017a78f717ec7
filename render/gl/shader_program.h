#pragma once
// Compiles and links a program from embedded shaders with a list of #defines. Internal.
#include <string>
#include <vector>

#include "render/gl/gl_objects.h"

namespace tfwb {

// Throws GlError with the compiler's or linker's log when a stage fails. `prelude` (GLSL text,
// such as declarations both stages share) follows the #defines in both stages.
GlProgram build_program(const GlApi& gl, const std::string& vertex_name, const std::string& fragment_name,
                        const std::vector<std::string>& defines, const std::string& prelude = "");

}  // namespace tfwb
