# The TCU firmware library: the same sources for the host, the Cortex-M7 and armhf.
# It depends on nothing but the C++ standard library's freestanding-friendly headers.
add_library(amtcal_tcu STATIC
  src/input_conditioning.cpp
  src/actuator_calibration_ranges.cpp
  src/actuator_control.cpp
  src/asmc.cpp
  src/clutch_position_controller.cpp
  src/current_controller.cpp
  src/fuzzy_tuner.cpp
  src/pi_controller.cpp
  src/position_trajectory.cpp
  src/robust_differentiator.cpp
  src/sliding_mode_controller.cpp
  src/super_twisting.cpp
  src/sync_pi_controller.cpp
  src/sync_valves.cpp
  src/tcu.cpp
  src/trajectory_map.cpp
  src/crc8_sae_j1850.cpp
  src/e2e_profile1.cpp
  src/can_signal_codec.cpp
  src/can_rx.cpp
  src/can_tx.cpp
  src/shift_strategy.cpp
  src/dem.cpp
  src/diagnostic_monitors.cpp
  src/fault_reaction.cpp
  src/shift_management.cpp
  src/gear_shift_state_machine.cpp
  src/launch_control.cpp
)
add_library(amtcal::tcu ALIAS amtcal_tcu)
target_include_directories(amtcal_tcu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
amtcal_tcu_flags(amtcal_tcu)

# Trajectory maps compiled in as constant tables (docs/MAP_FORMAT.md). Point AMTCAL_TCU_MAPS
# at a campaign's maps to build a TCU with them; the default is the thesis's 1->2 calibration.
include(AmtcalTcuTables)
set(AMTCAL_TCU_MAPS ${CMAKE_CURRENT_SOURCE_DIR}/maps/thesis_1_2_power_upshift.csv
    CACHE STRING "Trajectory map CSV files compiled into the tcu library (;-separated)")
amtcal_tcu_tables(amtcal_tcu MAPS ${AMTCAL_TCU_MAPS})
# The actuator calibration compiled in (docs/TUNING.md): the GA-tuned result of
# configs/tune_thesis.toml; tcu::default_actuator_calibration() returns it.
set(AMTCAL_TCU_CALIBRATION ${CMAKE_CURRENT_SOURCE_DIR}/calibration/actuator_default.csv
    CACHE FILEPATH "Actuator calibration CSV compiled into the tcu library")
amtcal_tcu_calibration(amtcal_tcu CALIBRATION ${AMTCAL_TCU_CALIBRATION})
# docs/CALIBRATION_PARAMETERS.md from the schema (the ctest calibration_docs_current checks it).
add_custom_target(amtcal_calibration_docs
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/../cmake/generators/amtcal_schemagen.py
          --schema ${CMAKE_CURRENT_SOURCE_DIR}/calibration/schema.toml
          --docs ${CMAKE_CURRENT_SOURCE_DIR}/../docs/CALIBRATION_PARAMETERS.md
  COMMENT "Regenerating docs/CALIBRATION_PARAMETERS.md from tcu/calibration/schema.toml"
  VERBATIM)

# Dependency rule: tcu must never include a plant or calib header (nor Eigen, SUNDIALS, ...).
# Their include paths are not visible to this target, so such an include fails to compile;
# this configure-time scan says why in plain words.
file(GLOB_RECURSE _tcu_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/* ${CMAKE_CURRENT_SOURCE_DIR}/include/*)
foreach(_f IN LISTS _tcu_sources)
  file(STRINGS ${_f} _bad REGEX "#[ \t]*include[ \t]*[<\"](amtcal/(plant|calib)/|Eigen/|sundials/|cvode/|nlopt|iostream|fstream|thread|mutex)")
  if(_bad)
    message(FATAL_ERROR "tcu rule violated in ${_f}: ${_bad} (see docs/CODING_RULES.md)")
  endif()
endforeach()

# Footprint image for the microcontroller: links the library into a minimal bare-metal
# program so arm-none-eabi-size reports what a real TCU build would carry.
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  add_executable(amtcal_tcu_footprint footprint/footprint_main.cpp)
  target_link_libraries(amtcal_tcu_footprint PRIVATE amtcal_tcu)
  amtcal_tcu_flags(amtcal_tcu_footprint)
  target_link_options(amtcal_tcu_footprint PRIVATE -specs=nano.specs -specs=nosys.specs -Wl,--gc-sections
                      -Wl,-Map=${CMAKE_BINARY_DIR}/amtcal_tcu_footprint.map)
  set_target_properties(amtcal_tcu_footprint PROPERTIES SUFFIX ".elf")
  add_custom_command(TARGET amtcal_tcu_footprint POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DSIZE_TOOL=${CMAKE_SIZE} -DNM=${CMAKE_NM} -DELF=$<TARGET_FILE:amtcal_tcu_footprint>
            -P ${PROJECT_SOURCE_DIR}/cmake/PrintFootprint.cmake
    VERBATIM)
endif()
