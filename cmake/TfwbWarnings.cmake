# Warnings and sanitizers for tfwb's own targets (not for third-party code).
add_library(tfwb_options INTERFACE)
target_compile_options(tfwb_options INTERFACE -Wall -Wextra -Wpedantic)
if(TFWB_SANITIZE)
  target_compile_options(tfwb_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(tfwb_options INTERFACE -fsanitize=address,undefined)
endif()
if(TFWB_FUZZ)
  # Coverage for libFuzzer in every tfwb library; the fuzz targets link libFuzzer itself.
  target_compile_options(tfwb_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  target_link_options(tfwb_options INTERFACE -fsanitize=address,undefined)
endif()
