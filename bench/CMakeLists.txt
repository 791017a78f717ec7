# Benchmarks (Google Benchmark). Not tests: run by hand, results go to bench/RESULTS.md.
file(GLOB TFWB_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src IN LISTS TFWB_BENCH_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE tfwb_options tfwb_render tfwb_widgets tfwb_classify benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE TFWB_SHARED_DATA_DIR="${TFWB_SHARED_DATA_DIR}"
    TFWB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# The app's scene cache has no window: its benchmark compiles it in from app/ (as its test does).
target_sources(bench_document_scene PRIVATE ${PROJECT_SOURCE_DIR}/app/document_scene.cpp
  ${PROJECT_SOURCE_DIR}/app/progress.cpp ${PROJECT_SOURCE_DIR}/app/lighting_args.cpp)
target_link_libraries(bench_document_scene PRIVATE CLI11::CLI11)
