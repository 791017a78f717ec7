# classify: the core. Volumes, loaders, gradients, histograms, TF tables,
# pre-integration, probing. No OpenGL, no windowing.
file(GLOB_RECURSE TFWB_CLASSIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tfwb_classify STATIC ${TFWB_CLASSIFY_SOURCES})
target_include_directories(tfwb_classify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tfwb_classify
  PUBLIC opencv_core Threads::Threads
  PRIVATE tfwb_options opencv_imgproc opencv_imgcodecs ZLIB::ZLIB gdcmMSFF
          pugixml::pugixml LibLZMA::LibLZMA PkgConfig::LZ4)
