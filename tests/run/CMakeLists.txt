mjrescue_test(run scenario_run_test LIBS mjrescue_run opencv_imgcodecs)
mjrescue_test(run map_recorder_test LIBS mjrescue_run)
mjrescue_test(run object_mapping_test LIBS mjrescue_run)
mjrescue_test(run range_sweep_test LIBS mjrescue_run)
mjrescue_test(run visibility_sweep_test LIBS mjrescue_run nlohmann_json::nlohmann_json)
mjrescue_test(run sweep_test LIBS mjrescue_run mjrescue_scenes mjrescue_sensor nlohmann_json::nlohmann_json)
mjrescue_test(run expectations_test LIBS mjrescue_run)
mjrescue_test(run run_report_test LIBS mjrescue_run opencv_imgcodecs opencv_imgproc)
# The report in headless Chromium: loads with no console error and no network request, and
# the map shows (skipped, exit 77, where chromium is not installed).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME run/report_browser_test
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py
          --mjrescue $<TARGET_FILE:mjrescue>
          --scenario ${PROJECT_SOURCE_DIR}/scenes/scenarios/rubble_ci.yaml --duration 12)
set_tests_properties(run/report_browser_test PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 600 ENVIRONMENT "EGL_PLATFORM=surfaceless;${MJRESCUE_TEST_ENV}")
# A four-job sweep through sbatch on a one-node Slurm started on localhost, collected and
# compared with local workers (skipped, exit 77, where Slurm is not installed or not root:
# scripts/setup.sh --with-slurm; docs/slurm.md).
add_test(NAME run/slurm_sweep_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:mjrescue>
          ${PROJECT_SOURCE_DIR}/scenes/sweeps/tiny_no_render.yaml)
set_tests_properties(run/slurm_sweep_test PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE ENVIRONMENT "${MJRESCUE_TEST_ENV}")
