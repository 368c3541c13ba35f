# scenes: MJCF documents, procedural assets, worlds, scenario files, mesh import.
add_library(mjrescue_scenes
  mjcf.cc
)
target_include_directories(mjrescue_scenes PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(mjrescue_scenes PRIVATE ${MJRESCUE_WARNINGS})
target_link_libraries(mjrescue_scenes PUBLIC mjrescue_sim Eigen3::Eigen)
