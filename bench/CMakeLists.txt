# Benchmarks: executables that print figures and ratios measured in one run (not tests).
add_executable(render_bench render_bench.cc)
target_compile_options(render_bench PRIVATE ${MJRESCUE_WARNINGS})
target_compile_definitions(render_bench PRIVATE MJRESCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(render_bench PRIVATE mjrescue_sim)
