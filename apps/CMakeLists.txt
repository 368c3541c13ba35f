add_executable(mjrescue
  mjrescue.cc
  generate_command.cc
  dataset_command.cc
  render_command.cc
  scenes_command.cc
  run_command.cc
  train_command.cc
  detect_command.cc
  detect_options.cc
  eval_command.cc
  cascade_command.cc
  range_sweep_command.cc
  corrupt_command.cc
  visibility_sweep_command.cc
  sweep_command.cc
)
target_compile_options(mjrescue PRIVATE ${MJRESCUE_WARNINGS})
mjrescue_module_headers(mjrescue apps)
target_link_libraries(mjrescue PRIVATE mjrescue_sim CLI11::CLI11)
target_link_libraries(mjrescue PRIVATE mjrescue_run mjrescue_sensor mjrescue_scenes)
target_link_libraries(mjrescue PRIVATE mjrescue_scenes opencv_imgproc opencv_imgcodecs)
target_link_libraries(mjrescue PRIVATE mjrescue_dataset mjrescue_cascade mjrescue_eval)
