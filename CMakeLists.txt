cmake_minimum_required(VERSION 3.22)
project(mjrescue VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MJRESCUE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MJRESCUE_BUILD_BENCH "Build the benchmarks" ON)
# Sanitizers for every target of the project (docs/hardening.md): "address,undefined" or
# "thread"; empty (the default) for none. Any report stops the process with an error.
set(MJRESCUE_SANITIZE "" CACHE STRING "Sanitizers: address,undefined | thread | empty")
if(MJRESCUE_SANITIZE)
  if(NOT MJRESCUE_SANITIZE MATCHES "^(address,undefined|undefined,address|address|undefined|thread)$")
    message(FATAL_ERROR "MJRESCUE_SANITIZE: '${MJRESCUE_SANITIZE}' is not one of "
                        "address,undefined | address | undefined | thread")
  endif()
  # -O1 and line tables only: the sanitizers' usual build, twice as quick to compile as -O3.
  add_compile_options(-fsanitize=${MJRESCUE_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=${MJRESCUE_SANITIZE})
endif()
# libFuzzer builds of the fuzz targets (tests/fuzz/, docs/hardening.md): clang only; every
# target is instrumented for coverage. Use with MJRESCUE_SANITIZE=address,undefined.
option(MJRESCUE_FUZZ "Build tests/fuzz/ as libFuzzer binaries (clang)" OFF)
if(MJRESCUE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MJRESCUE_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Dependencies: Debian 12 packages only (scripts/setup.sh installs them).
find_package(mujoco 2.2.2 REQUIRED)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(TBB REQUIRED)  # the cascade scans' nested tasks (sensor/cascade_detector.cc)

set(MJRESCUE_WARNINGS -Wall -Wextra -Wno-unused-parameter)

# Layering, enforced by the compiler: a module target's include root is a folder of the
# build tree that holds a link to that module's sources and nothing else, so a file sees
# the headers of its own module and of the modules its target links, never one above it
# (../shared/ARCHITECTURE.md; tests/layering_test.cc checks the include graph).
function(mjrescue_module_headers target module_dir)
  set(root ${PROJECT_BINARY_DIR}/include/${target})
  get_filename_component(parent ${root}/${module_dir} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT EXISTS ${root}/${module_dir})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${module_dir} ${root}/${module_dir} SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC ${root})
endfunction()

add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(scenes)
add_subdirectory(sensor)
add_subdirectory(training)
add_subdirectory(mapping)
add_subdirectory(run)
add_subdirectory(apps)

if(MJRESCUE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(MJRESCUE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
