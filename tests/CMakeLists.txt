# The environment of every test: llvmpipe on both cores, and under a sanitizer build
# (MJRESCUE_SANITIZE) the sanitizers' options, which make any report fail the test.
set(MJRESCUE_TEST_ENV "LP_NUM_THREADS=2")
if(MJRESCUE_SANITIZE)
  set(supp ${CMAKE_CURRENT_SOURCE_DIR}/sanitizers)
  if(MJRESCUE_SANITIZE MATCHES "address")
    # Mesa's DRI driver stays loaded, so that LeakSanitizer sees what its globals hold
    # (sanitizers/keep_dri_loaded.c); uninstrumented, it loads before the ASan runtime.
    add_library(keep_dri_loaded SHARED sanitizers/keep_dri_loaded.c)
    target_compile_options(keep_dri_loaded PRIVATE -fno-sanitize=all)
    target_link_options(keep_dri_loaded PRIVATE -fno-sanitize=all)
    target_link_libraries(keep_dri_loaded PRIVATE ${CMAKE_DL_LIBS})
    list(APPEND MJRESCUE_TEST_ENV "LD_PRELOAD=$<TARGET_FILE:keep_dri_loaded>")
  endif()
  list(APPEND MJRESCUE_TEST_ENV
    "ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:verify_asan_link_order=0"
    "LSAN_OPTIONS=suppressions=${supp}/lsan.supp:print_suppressions=0"
    "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1"
    "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=${supp}/tsan.supp")
endif()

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
  set_tests_properties(${dir}/${name} PROPERTIES ENVIRONMENT "${MJRESCUE_TEST_ENV}" TIMEOUT 900)
endfunction()

add_library(mjrescue_test_support STATIC test_support.cc)
mjrescue_module_headers(mjrescue_test_support tests)
target_link_libraries(mjrescue_test_support PUBLIC mjrescue_sim GTest::gtest)
target_compile_definitions(mjrescue_test_support PRIVATE
  MJRESCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MJRESCUE_BIN="$<TARGET_FILE:mjrescue>")

add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(mapping)
add_subdirectory(apps)
add_subdirectory(run)
add_subdirectory(scenes)
add_subdirectory(sensor)
add_subdirectory(training)
add_subdirectory(fuzz)

# Layering: the include graph of the sources points down the house only, and the build
# refuses an upward include (sim's include roots cannot see scenes/).
mjrescue_test(layering layering_test)
add_test(NAME layering/upward_include_fails
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only
          "-I$<JOIN:$<TARGET_PROPERTY:mjrescue_sim,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
          "-I$<JOIN:$<TARGET_PROPERTY:mjrescue_common,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
          ${CMAKE_CURRENT_SOURCE_DIR}/layering/sim_includes_scenes.cc
  COMMAND_EXPAND_LISTS)
set_tests_properties(layering/upward_include_fails PROPERTIES
  PASS_REGULAR_EXPRESSION "sim_includes_scenes.cc:6:[0-9]+: fatal error: scenes/world.h: No such file")
