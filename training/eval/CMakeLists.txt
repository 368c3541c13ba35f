# training/eval: scoring a detector against ground truth (matching, summary numbers, AP50,
# recall breakdowns), the report of `mjrescue eval` (JSON, Markdown, CSV, PLplot plots) and
# the evaluation itself (a dataset's records and images, cascades run over them). The maths
# and the report need no MuJoCo: boxes and scores in, files out.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET GLOBAL plplot)

add_library(mjrescue_eval
  evaluate.cc
  mem_plot.cc
  metrics.cc
  report.cc
)
mjrescue_module_headers(mjrescue_eval training/eval)
target_compile_options(mjrescue_eval PRIVATE ${MJRESCUE_WARNINGS})
target_link_libraries(mjrescue_eval
  PUBLIC mjrescue_common mjrescue_sensor opencv_core nlohmann_json::nlohmann_json
  PRIVATE mjrescue_dataset opencv_imgproc opencv_imgcodecs PkgConfig::PLPLOT)
