# One GoogleTest executable per test file, so a test file reads as one specification.
include(GoogleTest)
find_program(TFWB_TEEM_UNU NAMES teem-unu unu)

file(GLOB TFWB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS TFWB_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE tfwb_options tfwb_render tfwb_widgets tfwb_classify
    GTest::gtest_main opencv_imgcodecs)
  target_compile_definitions(${name} PRIVATE
    TFWB_SHARED_DATA_DIR="${TFWB_SHARED_DATA_DIR}"
    TFWB_TEEM_UNU="${TFWB_TEEM_UNU}"
    TFWB_TFWB_EXE="$<TARGET_FILE:tfwb>"
    TFWB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} tfwb)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endforeach()

# The app's scene cache has no window: its test compiles it in from app/.
target_sources(test_document_scene PRIVATE ${PROJECT_SOURCE_DIR}/app/document_scene.cpp
  ${PROJECT_SOURCE_DIR}/app/progress.cpp ${PROJECT_SOURCE_DIR}/app/lighting_args.cpp)
target_link_libraries(test_document_scene PRIVATE CLI11::CLI11)
# The scene export's test compares the exported TF with the bench scenes' (app/bench_scenes.h).
target_sources(test_scene_export PRIVATE ${PROJECT_SOURCE_DIR}/app/bench_scenes.cpp)
# Choosing mode and rate for an error target runs the app's scene and frame timing.
target_sources(test_error_target PRIVATE ${PROJECT_SOURCE_DIR}/app/error_target.cpp ${PROJECT_SOURCE_DIR}/app/timed_frame.cpp
  ${PROJECT_SOURCE_DIR}/app/cli_parse.cpp ${PROJECT_SOURCE_DIR}/app/document_scene.cpp ${PROJECT_SOURCE_DIR}/app/progress.cpp
  ${PROJECT_SOURCE_DIR}/app/lighting_args.cpp)
target_link_libraries(test_error_target PRIVATE CLI11::CLI11)
