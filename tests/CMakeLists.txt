# ctest suite. Labels: tcu (firmware unit tests, also run on armhf under qemu), rules
# (docs/CODING_RULES.md checks), plant, calib, sil, bus, cli (command lines and exit codes).
if(AMTCAL_GTEST_FROM_DEBIAN_SOURCE)
  # Cross builds: Debian's libgtest-dev ships the GoogleTest sources; build them with the
  # cross compiler (the packaged binaries are for the host architecture only).
  if(NOT EXISTS /usr/src/googletest/CMakeLists.txt)
    message(FATAL_ERROR "amtcal: /usr/src/googletest not found. Install the Debian package 'libgtest-dev'.")
  endif()
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
else()
  find_package(GTest QUIET CONFIG)
  if(NOT GTest_FOUND)
    message(FATAL_ERROR "amtcal: GoogleTest not found. Install the Debian package 'libgtest-dev' (tools/install-deps.sh).")
  endif()
endif()
include(GoogleTest)
include(AmtcalPythonTools)

# Per-test timeout: a hung test fails after 5 minutes instead of holding CI for ctest's default
# 25; under AddressSanitizer (debug preset, -O1) the SiL jobs run several times slower, so 15
# minutes there.
set(AMTCAL_TEST_TIMEOUT_S 300)
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  set(AMTCAL_TEST_TIMEOUT_S 900)
endif()

# amtcal_add_gtest(<name> LABEL <label> SOURCES ... LIBS ...)
function(amtcal_add_gtest name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # scratch_dir.hpp etc.
  amtcal_host_flags(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${AMTCAL_TEST_TIMEOUT_S} DISCOVERY_MODE PRE_TEST
                       DISCOVERY_TIMEOUT 60)
endfunction()

# The allocation counter of docs/CODING_RULES.md rule 1 (replaces the global allocator of
# every test binary that links it).
add_library(amtcal_test_allocation_counter OBJECT support/allocation_counter.cpp)
amtcal_host_flags(amtcal_test_allocation_counter)
target_include_directories(amtcal_test_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)

add_subdirectory(tcu)
add_subdirectory(rules)
if(CMAKE_CXX_COMPILER_ID MATCHES Clang)
  add_subdirectory(fuzz)
endif()
if(NOT AMTCAL_TCU_ONLY)
  add_subdirectory(plant)
  add_subdirectory(calib)
  add_subdirectory(bus)
  add_subdirectory(cli)
endif()
