# amtcal_tcu_tables(<target> MAPS <map.csv>...)
#
# Compiles trajectory map CSV files (docs/MAP_FORMAT.md) into constant tables of <target>
# (the tcu library): tools/mapgen/amtcal_mapgen.py validates every file and generates
# <build>/generated/<target>_trajectory_tables.cpp, which defines
# amtcal::tcu::compiled_trajectory_maps(). A bad map fails the build with
# file:line:column: field: reason. Works in every preset (the generator runs on the build host).
function(amtcal_tcu_tables target)
  cmake_parse_arguments(ARG "" "" "MAPS" ${ARGN})
  find_package(Python3 QUIET COMPONENTS Interpreter)
  if(NOT Python3_Interpreter_FOUND)
    message(FATAL_ERROR "amtcal: python3 not found (needed to compile calibration maps). Install the Debian package 'python3'.")
  endif()
  # Relative to this file, so a sub-project that adds tcu/ (the map round-trip test) finds it too.
  set(generator ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/../tools/mapgen/amtcal_mapgen.py)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/generated/${target}_trajectory_tables.cpp)
  foreach(map IN LISTS ARG_MAPS)
    if(NOT EXISTS ${map})
      message(FATAL_ERROR "amtcal_tcu_tables: map file ${map} does not exist")
    endif()
  endforeach()
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/generated)
  add_custom_command(
    OUTPUT ${out}
    COMMAND Python3::Interpreter ${generator} --out ${out} ${ARG_MAPS}
    DEPENDS ${generator} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/../tools/mapgen/amtcal_csv_file.py ${ARG_MAPS}
    COMMENT "Compiling ${target} trajectory maps: ${ARG_MAPS}"
    VERBATIM)
  target_sources(${target} PRIVATE ${out})
endfunction()

# amtcal_tcu_calibration(<target> CALIBRATION <calibration.csv>)
#
# Compiles an actuator calibration file (docs/TUNING.md) into constant data of <target>:
# tools/mapgen/amtcal_calgen.py (the maps generator's sibling, sharing its validation code)
# validates it and generates <build>/generated/include/amtcal/tcu/compiled_actuator_calibration.hpp
# with constexpr compiled_actuator_calibration(), which tcu::default_actuator_calibration()
# returns. A bad file fails the build with file:line:column: field: reason.
function(amtcal_tcu_calibration target)
  cmake_parse_arguments(ARG "" "CALIBRATION" "" ${ARGN})
  find_package(Python3 QUIET COMPONENTS Interpreter)
  if(NOT Python3_Interpreter_FOUND)
    message(FATAL_ERROR "amtcal: python3 not found (needed to compile the actuator calibration). Install the Debian package 'python3'.")
  endif()
  if(NOT EXISTS ${ARG_CALIBRATION})
    message(FATAL_ERROR "amtcal_tcu_calibration: calibration file ${ARG_CALIBRATION} does not exist")
  endif()
  # Relative to this file, so a project that adds tcu/ as a subdirectory finds them too.
  set(source_dir ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/..)
  set(generator ${source_dir}/tools/mapgen/amtcal_calgen.py)
  set(ranges ${source_dir}/tcu/include/amtcal/tcu/actuator_calibration_ranges.hpp)
  set(include_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/include)
  set(out ${include_dir}/amtcal/tcu/compiled_actuator_calibration.hpp)
  file(MAKE_DIRECTORY ${include_dir}/amtcal/tcu)
  add_custom_command(
    OUTPUT ${out}
    COMMAND Python3::Interpreter ${generator} --ranges ${ranges} --out ${out} ${ARG_CALIBRATION}
    DEPENDS ${generator} ${source_dir}/tools/mapgen/amtcal_csv_file.py ${ranges} ${ARG_CALIBRATION}
    COMMENT "Compiling ${target} actuator calibration: ${ARG_CALIBRATION}"
    VERBATIM)
  add_custom_target(${target}_calibration_header DEPENDS ${out})
  add_dependencies(${target} ${target}_calibration_header)
  target_sources(${target} PRIVATE ${out})
  target_include_directories(${target} PUBLIC ${include_dir})
endfunction()
