# run: one scenario run from file to log and summary, above sensors and mapping.
add_library(mjrescue_run
  scenario_run.cc
)
target_include_directories(mjrescue_run PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(mjrescue_run PRIVATE ${MJRESCUE_WARNINGS})
target_link_libraries(mjrescue_run PUBLIC mjrescue_sensor mjrescue_mapping mjrescue_scenes mjrescue_sim)
