# app: the tfwb executable. Glue only: parses the command line and calls the layers; app/gui/
# holds the workbench window (GLFW + Dear ImGui), the only place that knows the GUI toolkit.
file(GLOB TFWB_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
add_executable(tfwb ${TFWB_APP_SOURCES})
target_link_libraries(tfwb PRIVATE tfwb_options tfwb_scene tfwb_render tfwb_widgets tfwb_classify CLI11::CLI11
  opencv_imgcodecs opencv_imgproc PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
# Where `tfwb bench render` finds its volumes, and where it and the workbench find the shipped
# presets, when run from the build tree.
target_compile_definitions(tfwb PRIVATE TFWB_SHARED_DATA_DIR="${TFWB_SHARED_DATA_DIR}"
  TFWB_PRESETS_DIR="${PROJECT_SOURCE_DIR}/presets")
