cmake_minimum_required(VERSION 3.25)
project(amtcal VERSION 0.1.0 DESCRIPTION "Model-based shift-quality calibration for automated transmissions" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# AMTCAL_TCU_ONLY: build the firmware library (and, if tests are on, its unit tests) only.
# The cross presets set it: the microcontroller and the armhf emulator need nothing else.
option(AMTCAL_TCU_ONLY "Build only the tcu library and its tests (cross builds)" OFF)
option(AMTCAL_BUILD_TESTS "Build the ctest suite" ON)
option(AMTCAL_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(AMTCAL_GTEST_FROM_DEBIAN_SOURCE
       "Build GoogleTest from /usr/src/googletest (Debian libgtest-dev) instead of find_package; for cross builds"
       OFF)

# Every executable lands in <build>/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(AmtcalCompilerFlags)

add_subdirectory(tcu)

if(NOT AMTCAL_TCU_ONLY)
  include(AmtcalDependencies)
  add_subdirectory(plant)
  add_subdirectory(calib)
  add_subdirectory(bus)
endif()

if(AMTCAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(AMTCAL_BUILD_BENCHMARKS AND NOT AMTCAL_TCU_ONLY)
  add_subdirectory(bench)
endif()
