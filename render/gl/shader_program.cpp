#include "render/gl/shader_program.h"

#include "render/gl/gl_error.h"
#include "render/slicer/shader_sources.h"

namespace tfwb {
namespace {

GLuint compile(const GlApi& gl, GLenum stage, const std::string& name, const std::vector<std::string>& defines,
               const std::string& prelude) {
  std::string source = "#version 450 core\n";
  for (const auto& d : defines) source += "#define " + d + "\n";
  source += prelude;
  source += "#line 1\n";
  source += shader_source(name);
  const GLuint shader = gl.CreateShader(stage);
  const char* text = source.c_str();
  gl.ShaderSource(shader, 1, &text, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    gl.GetShaderInfoLog(shader, length, nullptr, log.data());
    gl.DeleteShader(shader);
    throw GlError("shader " + name + " does not compile:\n" + log);
  }
  return shader;
}

}  // namespace

GlProgram build_program(const GlApi& gl, const std::string& vertex_name, const std::string& fragment_name,
                        const std::vector<std::string>& defines, const std::string& prelude) {
  const GLuint vs = compile(gl, GL_VERTEX_SHADER, vertex_name, defines, prelude);
  GLuint fs = 0;
  try {
    fs = compile(gl, GL_FRAGMENT_SHADER, fragment_name, defines, prelude);
  } catch (...) {
    gl.DeleteShader(vs);
    throw;
  }
  GlProgram program(&gl, gl.CreateProgram());
  gl.AttachShader(program.id(), vs);
  gl.AttachShader(program.id(), fs);
  gl.LinkProgram(program.id());
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    gl.GetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    gl.GetProgramInfoLog(program.id(), length, nullptr, log.data());
    throw GlError("program " + vertex_name + " + " + fragment_name + " does not link:\n" + log);
  }
  return program;
}

}  // namespace tfwb
