mjrescue_test(apps render_command_test LIBS mjrescue_sim nlohmann_json::nlohmann_json opencv_imgcodecs)
mjrescue_test(apps run_command_test LIBS mjrescue_sim nlohmann_json::nlohmann_json)
mjrescue_test(apps byte_identity_test)
mjrescue_test(apps corrupt_command_test LIBS mjrescue_sensor nlohmann_json::nlohmann_json opencv_imgcodecs)
mjrescue_test(apps sweep_command_test LIBS nlohmann_json::nlohmann_json yaml-cpp)

# Faults with nothing lost, and determinism (tests/apps/fault_test.py, docs/hardening.md):
# the commands that write data, each killed at 20 seeded instants, short of disk space,
# given bad inputs and odd paths; the others run twice (with 1 and 2 threads or workers).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
function(mjrescue_fault_test name command mode)
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fault_test.py
                   --mjrescue $<TARGET_FILE:mjrescue> --source ${PROJECT_SOURCE_DIR}
                   --command ${command} --mode ${mode})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${MJRESCUE_TEST_ENV}" TIMEOUT 1800
                       SKIP_RETURN_CODE 77)
endfunction()
foreach(command generate train run sweep merge export)
  mjrescue_fault_test(faults/${command} ${command} all)
endforeach()
foreach(command render detect eval corrupt stats preview mirror range-sweep visibility-sweep)
  mjrescue_fault_test(determinism/${command} ${command} determinism)
endforeach()
