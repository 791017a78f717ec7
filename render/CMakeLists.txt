# render: OpenGL renderer, context backends, CPU reference integrator. Knows no widgets.
#   gl/         contexts (OSMesa, EGL, GLFW, shared), the GL API loader, objects, programs,
#               targets, the texture storage worker
#   slicer/     the slice renderer: frame plan, passes, proxy geometry, textures, shaders/
#   reference/  the CPU reference integrator that errors are measured against
#   image/      RGBA images and their files
# GL headers stay private to this folder; slicer/shaders/*.glsl are embedded at build time, and
# the programs that slicer/shaders/*.parts stitch from the parts in slicer/shaders/slice/.
file(GLOB_RECURSE TFWB_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB TFWB_RENDER_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slicer/shaders/*.glsl)
file(GLOB TFWB_RENDER_PROGRAMS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slicer/shaders/*.parts)
file(GLOB TFWB_RENDER_SHADER_PARTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slicer/shaders/*/*.glsl)

set(TFWB_SHADER_CPP ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
add_custom_command(
  OUTPUT ${TFWB_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${TFWB_SHADER_CPP} "-DSHADERS=${TFWB_RENDER_SHADERS}"
          "-DPROGRAMS=${TFWB_RENDER_PROGRAMS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/slicer/embed_shaders.cmake
  DEPENDS ${TFWB_RENDER_SHADERS} ${TFWB_RENDER_PROGRAMS} ${TFWB_RENDER_SHADER_PARTS}
          ${CMAKE_CURRENT_SOURCE_DIR}/slicer/embed_shaders.cmake
  COMMENT "Embedding render/slicer/shaders/"
  VERBATIM)

# Mesa's OSMesa never frees a framebuffer it makes per context; LeakSanitizer would report it.
# gl/lsan_mesa.supp names only Mesa's library and is compiled in as __lsan_default_suppressions
# (linked through gl/osmesa_context.cpp), so sanitized builds need no environment set-up.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/gl/lsan_mesa.supp TFWB_LSAN_SUPPRESSIONS)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/lsan_mesa.supp)
configure_file(gl/lsan_suppressions.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/lsan_suppressions.cpp @ONLY)

add_library(tfwb_render STATIC ${TFWB_RENDER_SOURCES} ${TFWB_SHADER_CPP}
  ${CMAKE_CURRENT_BINARY_DIR}/lsan_suppressions.cpp)
target_link_libraries(tfwb_render PUBLIC tfwb_classify
  PUBLIC glm::glm
  PRIVATE tfwb_options PkgConfig::OSMESA OpenGL::EGL glfw opencv_imgcodecs)
