# libFuzzer targets (TFWB_FUZZ=ON, clang only): one per parser a user's file reaches, built with
# ASan + UBSan; fuzz/run.sh builds them into build-fuzz/ and runs each over its corpus
# (fuzz/corpus/<target>/) with its dictionary (fuzz/dict/<format>.dict). docs/fuzzing.md.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TFWB_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14 "
                      "-DCMAKE_C_COMPILER=clang-14")
endif()

# tfwb_fuzz_target(NAME SOURCES... LIBS libs...)
function(tfwb_fuzz_target name)
  cmake_parse_arguments(FUZZ "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${FUZZ_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE tfwb_options ${FUZZ_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# The volume readers: header parser and data path of each.
tfwb_fuzz_target(fuzz_nrrd SOURCES targets/fuzz_nrrd.cpp LIBS tfwb_classify)
tfwb_fuzz_target(fuzz_nifti SOURCES targets/fuzz_nifti.cpp LIBS tfwb_classify)
tfwb_fuzz_target(fuzz_metaimage SOURCES targets/fuzz_metaimage.cpp LIBS tfwb_classify)
# The DICOM (GDCM underneath), legacy VTK, VTK XML image data and SLC readers.
tfwb_fuzz_target(fuzz_dicom SOURCES targets/fuzz_dicom.cpp LIBS tfwb_classify)
tfwb_fuzz_target(fuzz_vtk SOURCES targets/fuzz_vtk.cpp LIBS tfwb_classify)
tfwb_fuzz_target(fuzz_vti SOURCES targets/fuzz_vti.cpp LIBS tfwb_classify)
tfwb_fuzz_target(fuzz_slc SOURCES targets/fuzz_slc.cpp LIBS tfwb_classify)

# The presets.
tfwb_fuzz_target(fuzz_preset_json SOURCES targets/fuzz_preset_json.cpp LIBS tfwb_widgets)
tfwb_fuzz_target(fuzz_paraview_preset SOURCES targets/fuzz_paraview_preset.cpp LIBS tfwb_widgets)

# The GUI script parser: its two sources from app/gui (they need GLFW's key codes only) and the
# anatomical view names it checks (render/anatomical_view.cpp, with the camera it builds on).
tfwb_fuzz_target(fuzz_gui_script
  SOURCES targets/fuzz_gui_script.cpp ${PROJECT_SOURCE_DIR}/app/gui/script.cpp ${PROJECT_SOURCE_DIR}/app/gui/tools.cpp
          ${PROJECT_SOURCE_DIR}/render/anatomical_view.cpp ${PROJECT_SOURCE_DIR}/render/camera.cpp
  LIBS tfwb_widgets tfwb_classify glfw)
