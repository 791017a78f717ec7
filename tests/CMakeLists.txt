# One GoogleTest executable per test file, so a test file reads as one specification.
include(GoogleTest)
find_program(TFWB_TEEM_UNU NAMES teem-unu unu)

# tests/<layer>/test_*.cpp mirror the libraries; shared fixtures and helpers are in tests/support/.
# The helpers of tests/support/test_support.cpp, compiled once for every test executable.
add_library(tfwb_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp)
target_include_directories(tfwb_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tfwb_test_support PUBLIC tfwb_options tfwb_scene tfwb_render tfwb_widgets tfwb_classify
  GTest::gtest opencv_imgcodecs opencv_videoio)
target_compile_definitions(tfwb_test_support PUBLIC
  TFWB_SHARED_DATA_DIR="${TFWB_SHARED_DATA_DIR}"
  TFWB_TEEM_UNU="${TFWB_TEEM_UNU}"
  TFWB_TFWB_EXE="$<TARGET_FILE:tfwb>"
  TFWB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB_RECURSE TFWB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# Under the sanitizers every test runs several times slower: a longer limit there.
set(TFWB_TEST_TIMEOUT 300)
if(TFWB_SANITIZE)
  set(TFWB_TEST_TIMEOUT 1800)
endif()
foreach(src IN LISTS TFWB_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE tfwb_test_support GTest::gtest_main)
  add_dependencies(${name} tfwb)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${TFWB_TEST_TIMEOUT})
endforeach()


# The rules of the code base, checked on the sources, each checker shown to catch what it forbids:
# includes point down the layers (DESIGN.md); no file over 500 lines, no function over 120.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME code_shape COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_code_shape.py ${PROJECT_SOURCE_DIR})
add_test(NAME code_shape_self_test COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_code_shape.py --self-test)
add_test(NAME layering COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME layering_self_test COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_layers.py --self-test)
