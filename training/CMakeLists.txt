# training: dataset generation and its formats (OpenCV, COCO, YOLO, .vec).
add_library(mjrescue_training
  classes.cc
  coco_writer.cc
  dataset_config.cc
  dataset_generator.cc
  dataset_stats.cc
  dataset_writer.cc
  file_util.cc
  image_maker.cc
  image_record.cc
  job_plan.cc
  opencv_writer.cc
  rle.cc
  sample_filters.cc
  scene_randomiser.cc
  scene_source.cc
  training_box.cc
  vec_file.cc
  viewpoint_sampler.cc
  world_scene_source.cc
  yolo_writer.cc
)
target_include_directories(mjrescue_training PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(mjrescue_training PRIVATE ${MJRESCUE_WARNINGS})
target_compile_definitions(mjrescue_training PRIVATE MJRESCUE_VERSION="${PROJECT_VERSION}")
target_link_libraries(mjrescue_training
  PUBLIC mjrescue_sim mujoco::mujoco opencv_core nlohmann_json::nlohmann_json
  PRIVATE mjrescue_scenes yaml-cpp opencv_imgproc opencv_imgcodecs)
