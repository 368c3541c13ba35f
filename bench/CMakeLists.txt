# Benchmarks: executables that print figures and ratios measured in one run (not tests).
# What several of them share: a shipped scenario's robot camera view.
add_library(mjrescue_bench_support STATIC scenario_camera.cc)
mjrescue_module_headers(mjrescue_bench_support bench)
target_compile_options(mjrescue_bench_support PRIVATE ${MJRESCUE_WARNINGS})
target_link_libraries(mjrescue_bench_support PUBLIC mjrescue_sim PRIVATE mjrescue_run mjrescue_scenes)

add_executable(render_bench render_bench.cc)
target_compile_options(render_bench PRIVATE ${MJRESCUE_WARNINGS})
target_compile_definitions(render_bench PRIVATE MJRESCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(render_bench PRIVATE mjrescue_sim)

add_executable(scenes_bench scenes_bench.cc)
target_compile_options(scenes_bench PRIVATE ${MJRESCUE_WARNINGS})
target_compile_definitions(scenes_bench PRIVATE MJRESCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(scenes_bench PRIVATE mjrescue_scenes mjrescue_sim)

add_executable(generate_bench generate_bench.cc)
target_compile_options(generate_bench PRIVATE ${MJRESCUE_WARNINGS})
target_link_libraries(generate_bench PRIVATE mjrescue_dataset mjrescue_sim opencv_imgcodecs)

add_executable(face_cascade_bench face_cascade_bench.cc)
target_compile_options(face_cascade_bench PRIVATE ${MJRESCUE_WARNINGS})
target_link_libraries(face_cascade_bench PRIVATE mjrescue_scenes mjrescue_sim opencv_objdetect opencv_imgproc)

add_executable(run_bench run_bench.cc)
target_compile_options(run_bench PRIVATE ${MJRESCUE_WARNINGS})
target_compile_definitions(run_bench PRIVATE MJRESCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(run_bench PRIVATE mjrescue_run mjrescue_scenes mjrescue_sim)

add_executable(train_bench train_bench.cc)
target_compile_options(train_bench PRIVATE ${MJRESCUE_WARNINGS})
target_link_libraries(train_bench PRIVATE mjrescue_cascade)

add_executable(detect_bench detect_bench.cc)
target_compile_options(detect_bench PRIVATE ${MJRESCUE_WARNINGS})
target_compile_definitions(detect_bench PRIVATE MJRESCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(detect_bench PRIVATE mjrescue_sensor opencv_objdetect opencv_imgproc opencv_imgcodecs)

add_executable(vision_bench vision_bench.cc)
target_compile_options(vision_bench PRIVATE ${MJRESCUE_WARNINGS})
target_compile_definitions(vision_bench PRIVATE MJRESCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(vision_bench PRIVATE mjrescue_run mjrescue_scenes mjrescue_sensor mjrescue_sim opencv_imgcodecs opencv_imgproc)

add_executable(corruption_bench corruption_bench.cc)
target_compile_options(corruption_bench PRIVATE ${MJRESCUE_WARNINGS})
target_compile_definitions(corruption_bench PRIVATE MJRESCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(corruption_bench PRIVATE mjrescue_bench_support mjrescue_sensor mjrescue_sim opencv_imgproc)

add_executable(fog_compare fog_compare.cc)
target_compile_options(fog_compare PRIVATE ${MJRESCUE_WARNINGS})
target_compile_definitions(fog_compare PRIVATE MJRESCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fog_compare PRIVATE mjrescue_bench_support mjrescue_eval mjrescue_sensor mjrescue_sim opencv_imgproc PkgConfig::PLPLOT)

add_executable(particle_compare particle_compare.cc)
target_compile_options(particle_compare PRIVATE ${MJRESCUE_WARNINGS})
target_link_libraries(particle_compare PRIVATE mjrescue_eval mjrescue_run mjrescue_sensor mjrescue_sim opencv_imgproc PkgConfig::PLPLOT)
