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

# Dependencies: Debian 12 packages only (scripts/setup.sh installs them).
find_package(mujoco 2.2.2 REQUIRED)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(assimp REQUIRED)

set(MJRESCUE_WARNINGS -Wall -Wextra -Wno-unused-parameter)

add_subdirectory(sim)
add_subdirectory(scenes)
add_subdirectory(sensor)
add_subdirectory(training)
add_subdirectory(mapping)
add_subdirectory(apps)

if(MJRESCUE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(MJRESCUE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
