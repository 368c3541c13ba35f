# run: one scenario run from file to log and summary, above sensors and mapping.
add_library(mjrescue_run
  scenario_run.cc
  expectations.cc
  report.cc
  visibility_sweep.cc
  object_mapping.cc
  map_recorder.cc
  plot_panel.cc
  pose_source.cc
  range_sweep.cc
  range_sweep_report.cc
  sweep.cc
  sweep_cluster.cc
  sweep_report.cc
  sweep_workers.cc
)
mjrescue_module_headers(mjrescue_run run)
target_compile_options(mjrescue_run PRIVATE ${MJRESCUE_WARNINGS})
target_link_libraries(mjrescue_run PUBLIC mjrescue_sensor mjrescue_mapping mjrescue_scenes mjrescue_sim)
# The range sweep's chart is drawn with PLplot through training/eval's MemPlot.
target_link_libraries(mjrescue_run PRIVATE mjrescue_eval PkgConfig::PLPLOT opencv_imgproc)
