# common: the base below every module: seeded RNG, checks, atomic file writing, PNG
# encoding, the strict YAML reader, the progress bar, shell quoting. No MuJoCo.
add_library(mjrescue_common
  file_io.cc
  option_error.cc
  png.cc
  progress_bar.cc
  shell_quote.cc
  yaml_reader.cc
)
mjrescue_module_headers(mjrescue_common common)
target_compile_options(mjrescue_common PRIVATE ${MJRESCUE_WARNINGS})
target_link_libraries(mjrescue_common PUBLIC opencv_core yaml-cpp PRIVATE opencv_imgcodecs)
