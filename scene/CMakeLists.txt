# scene: the engine between app and the layers. A TF document's scene (tables, caches,
# background builds), frame settings from a document, timed frames, error targets, progressive
# renders, exports and the benchmark scenes. The CLI, the workbench, tests and benchmarks link
# it; it knows no command-line parser and no GUI toolkit.
file(GLOB_RECURSE TFWB_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tfwb_scene STATIC ${TFWB_SCENE_SOURCES})
target_link_libraries(tfwb_scene PUBLIC tfwb_render tfwb_widgets tfwb_classify
  PRIVATE tfwb_options opencv_imgcodecs opencv_imgproc opencv_videoio)
