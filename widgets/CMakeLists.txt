# widgets: classification widgets, the TF document, editing, presets. No GL, no GUI toolkit.
file(GLOB_RECURSE TFWB_WIDGETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(TFWB_WIDGETS_SOURCES)
  add_library(tfwb_widgets STATIC ${TFWB_WIDGETS_SOURCES})
  target_link_libraries(tfwb_widgets PUBLIC tfwb_classify nlohmann_json::nlohmann_json PRIVATE tfwb_options)
else()
  add_library(tfwb_widgets INTERFACE)
  target_link_libraries(tfwb_widgets INTERFACE tfwb_classify nlohmann_json::nlohmann_json)
endif()
