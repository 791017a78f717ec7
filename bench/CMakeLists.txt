# Benchmarks (Google Benchmark). Not tests: run by hand, results go to bench/RESULTS.md.
file(GLOB TFWB_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src IN LISTS TFWB_BENCH_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE tfwb_options tfwb_scene tfwb_render tfwb_widgets tfwb_classify benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE TFWB_SHARED_DATA_DIR="${TFWB_SHARED_DATA_DIR}"
    TFWB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

