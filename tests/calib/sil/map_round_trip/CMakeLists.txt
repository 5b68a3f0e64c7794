# The map round trip's "rebuilt TCU" (tests/calib/sil/test_map_round_trip.cmake): a separate
# CMake project that builds the tcu library from its sources with AMTCAL_TCU_MAPS pointing at a
# campaign's maps (cmake/generators/amtcal_mapgen.py generates the tables, exactly as in a firmware
# build), and links it with the main build's unchanged calib and plant libraries into the round-trip
# test.
# Inputs: AMTCAL_SOURCE_DIR, AMTCAL_TCU_MAPS, CALIB_LIB, PLANT_LIB, MDF4_LIB, MAP_DIR.
cmake_minimum_required(VERSION 3.25)
project(amtcal_map_round_trip LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
list(APPEND CMAKE_MODULE_PATH ${AMTCAL_SOURCE_DIR}/cmake)
include(AmtcalCompilerFlags)
set(AMTCAL_BUILD_BENCHMARKS OFF)
include(AmtcalDependencies)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED CONFIG)

add_subdirectory(${AMTCAL_SOURCE_DIR}/tcu tcu)

add_library(round_trip_plant STATIC IMPORTED)
set_target_properties(round_trip_plant PROPERTIES
  IMPORTED_LOCATION ${PLANT_LIB}
  INTERFACE_INCLUDE_DIRECTORIES ${AMTCAL_SOURCE_DIR}/plant/include
  INTERFACE_LINK_LIBRARIES "Eigen3::Eigen;SUNDIALS::cvode;SUNDIALS::arkode;SUNDIALS::nvecserial;SUNDIALS::sunmatrixdense;SUNDIALS::sunlinsoldense")
find_package(ZLIB REQUIRED)
add_library(round_trip_mdf4 STATIC IMPORTED)
set_target_properties(round_trip_mdf4 PROPERTIES IMPORTED_LOCATION ${MDF4_LIB} INTERFACE_LINK_LIBRARIES ZLIB::ZLIB)
add_library(round_trip_calib STATIC IMPORTED)
set_target_properties(round_trip_calib PROPERTIES
  IMPORTED_LOCATION ${CALIB_LIB}
  INTERFACE_INCLUDE_DIRECTORIES ${AMTCAL_SOURCE_DIR}/calib/include
  INTERFACE_LINK_LIBRARIES
    "amtcal_tcu;round_trip_plant;round_trip_mdf4;NLopt::nlopt_cxx;Threads::Threads;fmt::fmt;nlohmann_json::nlohmann_json;tomlplusplus::tomlplusplus")

add_executable(test_map_round_trip ${AMTCAL_SOURCE_DIR}/tests/calib/sil/test_map_round_trip.cpp)
target_link_libraries(test_map_round_trip PRIVATE round_trip_calib GTest::gtest_main)
target_compile_definitions(test_map_round_trip PRIVATE AMTCAL_ROUND_TRIP_MAP_DIR="${MAP_DIR}")
amtcal_host_flags(test_map_round_trip)
