# amtcal_tcu_tables(<target> MAPS <map.csv>...)
#
# Compiles trajectory map CSV files (docs/MAP_FORMAT.md) into constant tables of <target>
# (the tcu library): cmake/generators/amtcal_mapgen.py validates every file and generates
# <build>/generated/<target>_trajectory_tables.cpp, which defines
# amtcal::tcu::compiled_trajectory_maps(). A bad map fails the build with
# file:line:column: field: reason. Works in every preset (the generator runs on the build host).
# A relative map path is taken relative to the project source root (where the presets are run
# from, `cmake --preset ...`), not to tcu/ or the build directory; each map that does not exist,
# or is a directory, is named in a configure error.
function(amtcal_tcu_tables target)
  cmake_parse_arguments(ARG "" "" "MAPS" ${ARGN})
  if(NOT TARGET Python3::Interpreter)
    find_package(Python3 QUIET COMPONENTS Interpreter)
    if(NOT Python3_Interpreter_FOUND)
      message(FATAL_ERROR "amtcal: python3 not found (needed to compile calibration maps). Install the Debian package 'python3'.")
    endif()
  endif()
  # Relative to this file, so a sub-project that adds tcu/ (the map round-trip test) finds it too.
  set(generator ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/generators/amtcal_mapgen.py)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/generated/${target}_trajectory_tables.cpp)
  get_filename_component(source_root ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/.. ABSOLUTE)
  set(maps)
  foreach(map IN LISTS ARG_MAPS)
    cmake_path(ABSOLUTE_PATH map BASE_DIRECTORY ${source_root} NORMALIZE OUTPUT_VARIABLE resolved)
    if(NOT map STREQUAL resolved)
      set(where "${map} (relative to the project source root: ${resolved})")
    else()
      set(where "${map}")
    endif()
    # SEND_ERROR: every bad map is named in one configure run, and nothing is generated.
    if(NOT EXISTS ${resolved})
      message(SEND_ERROR "AMTCAL_TCU_MAPS: map file ${where} does not exist")
    elseif(IS_DIRECTORY ${resolved})
      message(SEND_ERROR "AMTCAL_TCU_MAPS: map file ${where} is a directory")
    endif()
    list(APPEND maps ${resolved})
  endforeach()
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/generated)
  add_custom_command(
    OUTPUT ${out}
    COMMAND Python3::Interpreter ${generator} --out ${out} ${maps}
    DEPENDS ${generator} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/generators/amtcal_csv_file.py
            ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/generators/amtcal_cli.py
            ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/generators/amtcal_schema.py
            ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/../tcu/calibration/schema.toml ${maps}
    COMMENT "Compiling ${target} trajectory maps: ${maps}"
    VERBATIM)
  target_sources(${target} PRIVATE ${out})
endfunction()

# amtcal_tcu_calibration(<target> CALIBRATION <calibration.csv>)
#
# The calibration schema and the actuator calibration file, compiled into constant data of
# <target>:
#  * cmake/generators/amtcal_schemagen.py reads tcu/calibration/schema.toml (every calibration
#    value, declared once) and generates <build>/generated/include/amtcal/tcu/schema/*.hpp: the
#    declarations of the calibration structs, the member-wise defaults of every unit, the actuator
#    id enum, range and accessor tables, and the host-test view of all values (docs/TUNING.md,
#    "Calibration schema");
#  * cmake/generators/amtcal_calgen.py (the maps generator's sibling, sharing its validation code
#    and taking its field list from the same schema) validates the CSV and generates
#    <build>/generated/include/amtcal/tcu/compiled_actuator_calibration.hpp with constexpr
#    compiled_actuator_calibration(), which tcu::default_actuator_calibration() returns.
# A bad schema or file fails the build with its message (file:line:column: field: reason).
function(amtcal_tcu_calibration target)
  cmake_parse_arguments(ARG "" "CALIBRATION" "" ${ARGN})
  find_package(Python3 3.11 QUIET COMPONENTS Interpreter)
  if(NOT Python3_Interpreter_FOUND)
    message(FATAL_ERROR "amtcal: python3 >= 3.11 not found (needed to compile the calibration schema). Install the Debian package 'python3'.")
  endif()
  if(NOT EXISTS ${ARG_CALIBRATION})
    message(FATAL_ERROR "amtcal_tcu_calibration: calibration file ${ARG_CALIBRATION} does not exist")
  endif()
  # Relative to this file, so a project that adds tcu/ as a subdirectory finds them too.
  set(source_dir ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/..)
  set(generators ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/generators)
  set(schema ${source_dir}/tcu/calibration/schema.toml)
  set(include_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/include)
  set(schema_dir ${include_dir}/amtcal/tcu/schema)
  # The generator names its headers (one per struct and block of the schema); a schema edit
  # re-runs this configure step, so a new struct or block needs no edit here.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
               ${schema} ${generators}/amtcal_schemagen.py ${generators}/amtcal_schema.py ${generators}/amtcal_cli.py)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} ${generators}/amtcal_schemagen.py --schema ${schema} --list-outputs
    OUTPUT_VARIABLE schema_names ERROR_VARIABLE schema_error RESULT_VARIABLE schema_result
    OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT schema_result EQUAL 0)
    message(FATAL_ERROR "amtcal_tcu_calibration: ${schema_error}")
  endif()
  string(REPLACE "\n" ";" schema_names "${schema_names}")
  set(schema_headers)
  foreach(name IN LISTS schema_names)
    list(APPEND schema_headers ${schema_dir}/${name})
  endforeach()
  set(out ${include_dir}/amtcal/tcu/compiled_actuator_calibration.hpp)
  file(MAKE_DIRECTORY ${schema_dir})
  add_custom_command(
    OUTPUT ${schema_headers}
    COMMAND Python3::Interpreter ${generators}/amtcal_schemagen.py --schema ${schema} --out-dir ${schema_dir}
    DEPENDS ${generators}/amtcal_schemagen.py ${generators}/amtcal_schema.py ${generators}/amtcal_cli.py ${schema}
    COMMENT "Generating ${target} calibration tables from ${schema}"
    VERBATIM)
  add_custom_command(
    OUTPUT ${out}
    COMMAND Python3::Interpreter ${generators}/amtcal_calgen.py --schema ${schema} --out ${out} ${ARG_CALIBRATION}
    DEPENDS ${generators}/amtcal_calgen.py ${generators}/amtcal_csv_file.py ${generators}/amtcal_cli.py
            ${generators}/amtcal_schema.py ${schema}
            ${ARG_CALIBRATION}
    COMMENT "Compiling ${target} actuator calibration: ${ARG_CALIBRATION}"
    VERBATIM)
  add_custom_target(${target}_calibration_header DEPENDS ${out} ${schema_headers})
  add_dependencies(${target} ${target}_calibration_header)
  target_sources(${target} PRIVATE ${out} ${schema_headers})
  target_include_directories(${target} PUBLIC ${include_dir})
endfunction()
