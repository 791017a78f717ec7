# render: OpenGL renderer, context backends, CPU reference integrator. Knows no widgets.
# GL headers stay private to this folder; shaders/*.glsl are embedded at build time.
file(GLOB TFWB_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB TFWB_RENDER_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl)

set(TFWB_SHADER_CPP ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
add_custom_command(
  OUTPUT ${TFWB_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${TFWB_SHADER_CPP} "-DSHADERS=${TFWB_RENDER_SHADERS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${TFWB_RENDER_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding render/shaders/*.glsl"
  VERBATIM)

add_library(tfwb_render STATIC ${TFWB_RENDER_SOURCES} ${TFWB_SHADER_CPP})
target_link_libraries(tfwb_render PUBLIC tfwb_classify
  PUBLIC glm::glm
  PRIVATE tfwb_options PkgConfig::OSMESA glfw opencv_imgcodecs)
