# scenes: MJCF documents, procedural assets, worlds, scenario files, mesh import.
add_library(mjrescue_scenes
  mjcf.cc
  # Procedural assets and mesh import.
  asset_factory.cc
  asset_util.cc
  chair.cc
  clutter.cc
  false_alarm.cc
  face_texture.cc
  mesh_builder.cc
  mesh_import.cc
  plant.cc
  surface_textures.cc
  victim.cc
  # Worlds, placement and scenario files.
  placement.cc
  scenario.cc
  world.cc
  worlds_indoor.cc
  worlds_outdoor.cc
  # Robots and the scenario's robots/sensors sections.
  robot_asset.cc
  robots_config.cc
)
mjrescue_module_headers(mjrescue_scenes scenes)
target_compile_options(mjrescue_scenes PRIVATE ${MJRESCUE_WARNINGS})
target_link_libraries(mjrescue_scenes PUBLIC mjrescue_sim Eigen3::Eigen opencv_core)
target_link_libraries(mjrescue_scenes PRIVATE opencv_imgproc opencv_imgcodecs assimp::assimp)
target_link_libraries(mjrescue_scenes PUBLIC yaml-cpp)
target_compile_definitions(mjrescue_scenes PRIVATE MJRESCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
