# mapping: localisation of detections (range, bearing, world position), tracks, scoring,
# the occupancy grid and its map image (2-D drawing only). Knows nothing of rendering.
add_library(mjrescue_mapping
  localisation.cc
  map_image.cc
  occupancy_grid.cc
  scoring.cc
  tracker.cc
)
mjrescue_module_headers(mjrescue_mapping mapping)
target_compile_options(mjrescue_mapping PRIVATE ${MJRESCUE_WARNINGS})
target_link_libraries(mjrescue_mapping PUBLIC mjrescue_sim Eigen3::Eigen opencv_core
  PRIVATE opencv_imgproc)
