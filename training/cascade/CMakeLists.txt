# training/cascade: the cascade trainer (feature pools so far).
add_library(mjrescue_cascade
  cascade_trainer.cc
  features.cc
  rendered_negatives.cc
  stage_trainer.cc
  train_run.cc
)
mjrescue_module_headers(mjrescue_cascade training/cascade)
target_compile_options(mjrescue_cascade PRIVATE ${MJRESCUE_WARNINGS})
target_link_libraries(mjrescue_cascade PUBLIC mjrescue_sensor PRIVATE mjrescue_dataset mjrescue_sim opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
