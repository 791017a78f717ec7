# render: OpenGL renderer, context backends, CPU reference integrator. Knows no widgets.
file(GLOB TFWB_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(TFWB_RENDER_SOURCES)
  add_library(tfwb_render STATIC ${TFWB_RENDER_SOURCES})
  target_link_libraries(tfwb_render PUBLIC tfwb_classify PRIVATE tfwb_options PkgConfig::OSMESA glm::glm)
else()
  add_library(tfwb_render INTERFACE)
  target_link_libraries(tfwb_render INTERFACE tfwb_classify)
endif()
