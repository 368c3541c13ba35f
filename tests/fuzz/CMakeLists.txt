# Fuzz targets for every parser of a user's file (docs/hardening.md). Built with
# MJRESCUE_FUZZ=ON (clang), each is a libFuzzer binary; otherwise each links
# fuzz_replay.cc. Either way CTest replays each target's corpus: the shipped files of its
# format, and tests/fuzz/corpus/<name>/ (seeds written here and every input a fuzzer found
# that crashed, kept as a regression test).
#   mjrescue_fuzz(<name> LIBS ... SEEDS <files or folders>)
function(mjrescue_fuzz name)
  cmake_parse_arguments(F "" "" "LIBS;SEEDS" ${ARGN})
  add_executable(${name}_fuzz ${name}_fuzz.cc)
  target_compile_options(${name}_fuzz PRIVATE ${MJRESCUE_WARNINGS})
  target_link_libraries(${name}_fuzz PRIVATE ${F_LIBS})
  mjrescue_module_headers(${name}_fuzz tests)
  target_compile_definitions(${name}_fuzz PRIVATE MJRESCUE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(replay_args "")
  if(MJRESCUE_FUZZ)
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    set(replay_args -runs=0)  # run the given inputs once, then stop
  else()
    target_sources(${name}_fuzz PRIVATE fuzz_replay.cc)
  endif()
  add_test(NAME fuzz/${name}_replay
           COMMAND ${name}_fuzz ${replay_args} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${F_SEEDS})
  set_tests_properties(fuzz/${name}_replay PROPERTIES ENVIRONMENT "${MJRESCUE_TEST_ENV}" TIMEOUT 300)
endfunction()

set(src ${PROJECT_SOURCE_DIR})
file(GLOB scenario_seeds ${src}/scenes/scenarios/*.yaml ${src}/scenes/sweeps/scenarios/*.yaml)
file(GLOB config_seeds ${src}/training/configs/*.yaml)
file(GLOB cascade_seeds ${src}/training/models/*.xml)
file(GLOB mjcf_seeds ${src}/scenes/builtin/*.xml)
file(GLOB sweep_seeds ${src}/scenes/sweeps/*.yaml)

mjrescue_fuzz(scenario LIBS mjrescue_run SEEDS ${scenario_seeds})
mjrescue_fuzz(dataset_config LIBS mjrescue_dataset SEEDS ${config_seeds})
mjrescue_fuzz(cascade LIBS mjrescue_sensor SEEDS ${cascade_seeds})
mjrescue_fuzz(vec LIBS mjrescue_dataset)
mjrescue_fuzz(mjcf LIBS mjrescue_sim SEEDS ${mjcf_seeds})
mjrescue_fuzz(mesh LIBS mjrescue_scenes)
mjrescue_fuzz(sweep LIBS mjrescue_run SEEDS ${sweep_seeds})
mjrescue_fuzz(sweep_results LIBS mjrescue_run)
mjrescue_fuzz(bg_list LIBS mjrescue_cascade)
