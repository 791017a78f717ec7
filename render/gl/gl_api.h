#pragma once
// The OpenGL 4.5 core functions tfwb's renderer calls, as a table of function pointers loaded
// from whichever context backend is current (OSMesaGetProcAddress, glfwGetProcAddress). No
// global GL symbols are used, so the OSMesa and GLFW/GLX backends can live in one process.
// Internal to render/: nothing outside this folder includes a GL header.
#include <GL/glcorearb.h>

#include <functional>

namespace tfwb {

// X(member, PFN type stem): member `Name` is loaded from "glName" and has type PFNGL<STEM>PROC.
#define TFWB_GL_FUNCTIONS(X)                                                                         \
  X(GetError, GETERROR) X(GetString, GETSTRING) X(GetIntegerv, GETINTEGERV) X(Finish, FINISH)         \
  X(Flush, FLUSH) X(Viewport, VIEWPORT) X(ClearColor, CLEARCOLOR) X(Clear, CLEAR)                    \
  X(Enable, ENABLE) X(Disable, DISABLE) X(BlendFunc, BLENDFUNC) X(BlendFuncSeparate, BLENDFUNCSEPARATE) X(BlendEquation, BLENDEQUATION)      \
  X(DepthMask, DEPTHMASK) X(DepthFunc, DEPTHFUNC) X(ClearDepth, CLEARDEPTH) X(ColorMask, COLORMASK) X(PixelStorei, PIXELSTOREI) X(ReadPixels, READPIXELS)                      \
  X(CreateTextures, CREATETEXTURES) X(DeleteTextures, DELETETEXTURES)                                \
  X(TextureStorage1D, TEXTURESTORAGE1D) X(TextureStorage2D, TEXTURESTORAGE2D)                        \
  X(TextureStorage3D, TEXTURESTORAGE3D) X(TextureSubImage1D, TEXTURESUBIMAGE1D)                      \
  X(TextureSubImage2D, TEXTURESUBIMAGE2D) X(TextureSubImage3D, TEXTURESUBIMAGE3D)                    \
  X(TextureParameteri, TEXTUREPARAMETERI) X(BindTextureUnit, BINDTEXTUREUNIT)                        \
  X(CreateFramebuffers, CREATEFRAMEBUFFERS) X(DeleteFramebuffers, DELETEFRAMEBUFFERS)                \
  X(NamedFramebufferTexture, NAMEDFRAMEBUFFERTEXTURE)                                                \
  X(CheckNamedFramebufferStatus, CHECKNAMEDFRAMEBUFFERSTATUS) X(BindFramebuffer, BINDFRAMEBUFFER)   \
  X(NamedFramebufferReadBuffer, NAMEDFRAMEBUFFERREADBUFFER)                                          \
  X(NamedFramebufferDrawBuffer, NAMEDFRAMEBUFFERDRAWBUFFER)                                          \
  X(CreateBuffers, CREATEBUFFERS) X(DeleteBuffers, DELETEBUFFERS) X(NamedBufferData, NAMEDBUFFERDATA) \
  X(CreateVertexArrays, CREATEVERTEXARRAYS) X(DeleteVertexArrays, DELETEVERTEXARRAYS)                \
  X(BindVertexArray, BINDVERTEXARRAY) X(VertexArrayVertexBuffer, VERTEXARRAYVERTEXBUFFER)            \
  X(VertexArrayAttribFormat, VERTEXARRAYATTRIBFORMAT)                                                \
  X(VertexArrayAttribBinding, VERTEXARRAYATTRIBBINDING)                                              \
  X(EnableVertexArrayAttrib, ENABLEVERTEXARRAYATTRIB) X(DrawArrays, DRAWARRAYS)                      \
  X(CreateShader, CREATESHADER) X(ShaderSource, SHADERSOURCE) X(CompileShader, COMPILESHADER)        \
  X(GetShaderiv, GETSHADERIV) X(GetShaderInfoLog, GETSHADERINFOLOG) X(DeleteShader, DELETESHADER)    \
  X(CreateProgram, CREATEPROGRAM) X(AttachShader, ATTACHSHADER) X(LinkProgram, LINKPROGRAM)          \
  X(GetProgramiv, GETPROGRAMIV) X(GetProgramInfoLog, GETPROGRAMINFOLOG)                              \
  X(DeleteProgram, DELETEPROGRAM) X(UseProgram, USEPROGRAM) X(GetUniformLocation, GETUNIFORMLOCATION) \
  X(ProgramUniform1i, PROGRAMUNIFORM1I) X(ProgramUniform1f, PROGRAMUNIFORM1F) X(ProgramUniform2f, PROGRAMUNIFORM2F)                        \
  X(ProgramUniform3f, PROGRAMUNIFORM3F) X(ProgramUniform4f, PROGRAMUNIFORM4F)                        \
  X(ProgramUniformMatrix4fv, PROGRAMUNIFORMMATRIX4FV) X(GetUniformiv, GETUNIFORMIV)                 \
  X(NamedBufferSubData, NAMEDBUFFERSUBDATA) X(BindBufferBase, BINDBUFFERBASE)                        \
  X(GetProgramResourceIndex, GETPROGRAMRESOURCEINDEX) X(GetProgramResourceiv, GETPROGRAMRESOURCEIV)       \
  X(GetTextureImage, GETTEXTUREIMAGE) X(TexImage3D, TEXIMAGE3D) X(GetTexLevelParameteriv, GETTEXLEVELPARAMETERIV) \
  X(CopyImageSubData, COPYIMAGESUBDATA)

struct GlApi {
#define TFWB_GL_MEMBER(name, stem) PFNGL##stem##PROC name = nullptr;
  TFWB_GL_FUNCTIONS(TFWB_GL_MEMBER)
#undef TFWB_GL_MEMBER
};

// A GL entry point as the backends return it (OSMESAproc, GLFWglproc).
using GlProc = void (*)();

// Fills every member through `lookup("glName")`; throws GlError naming the first missing one.
void load_gl_api(GlApi& api, const std::function<GlProc(const char* name)>& lookup);

// Throws GlError when glGetError reports an error, naming `what`.
void check_gl_error(const GlApi& gl, const char* what);

}  // namespace tfwb
