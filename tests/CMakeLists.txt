# One GoogleTest executable per test file, registered with CTest.
# mjrescue_test(<dir> <name> [LIBS ...]) builds tests/<dir>/<name>.cc.
function(mjrescue_test dir name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cc)
  target_compile_options(${name} PRIVATE ${MJRESCUE_WARNINGS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} mjrescue_test_support GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    MJRESCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MJRESCUE_BIN="$<TARGET_FILE:mjrescue>")
  add_dependencies(${name} mjrescue)
  add_test(NAME ${dir}/${name} COMMAND ${name})
  set_tests_properties(${dir}/${name} PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2" TIMEOUT 900)
endfunction()

add_library(mjrescue_test_support STATIC test_support.cc)
target_include_directories(mjrescue_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mjrescue_test_support PUBLIC mjrescue_sim GTest::gtest)
target_compile_definitions(mjrescue_test_support PRIVATE
  MJRESCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MJRESCUE_BIN="$<TARGET_FILE:mjrescue>")

add_subdirectory(sim)
add_subdirectory(apps)
add_subdirectory(run)
add_subdirectory(scenes)
add_subdirectory(sensor)
add_subdirectory(training)
