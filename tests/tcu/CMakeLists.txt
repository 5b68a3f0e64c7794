amtcal_add_gtest(test_tcu LABEL tcu
  SOURCES test_lookup_table.cpp test_input_conditioning.cpp test_tcu_step.cpp test_trajectory_map.cpp
          test_launch_control.cpp
  LIBS amtcal::tcu)
target_include_directories(test_tcu PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

# Actuator control: trajectory, super-twisting, differentiator, fuzzy tuner, PI,
# current loop, ASMC, clutch controller, calibration table; test plants in actuator_test_plant.hpp.
amtcal_add_gtest(test_tcu_actuator LABEL tcu
  SOURCES test_super_twisting.cpp test_robust_differentiator.cpp test_fuzzy_tuner.cpp test_pi_controller.cpp
          test_current_controller.cpp test_position_trajectory.cpp test_asmc_tracking.cpp test_sync_speed_difference.cpp
          test_clutch_controller.cpp test_actuator_calibration.cpp test_calibration_schema.cpp
  LIBS amtcal::tcu)
# Zero heap: tests/rules/test_no_heap_in_step.cpp drives the whole tcu_step (all units) through shifts.
# Shift management: CAN basic functions, shift strategy, diagnostics, gear-shift state machine.
amtcal_add_gtest(test_tcu_shift_management LABEL tcu
  SOURCES test_crc8_e2e.cpp test_can_signal_codec.cpp test_can_dbc_tables.cpp test_can_rx_tx.cpp
          test_shift_strategy.cpp test_dem.cpp test_diagnostic_monitors.cpp
          test_fault_reaction.cpp test_shift_management.cpp
          test_gear_shift_state_machine.cpp
  LIBS amtcal::tcu)
target_include_directories(test_tcu_shift_management PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_tcu_shift_management PRIVATE AMTCAL_DBC_FILE="${PROJECT_SOURCE_DIR}/tcu/can/amtcal_tcu.dbc")

# docs/CALIBRATION_PARAMETERS.md is generated from tcu/calibration/schema.toml and kept in git:
# it must be the table of the schema as it is (regenerate: cmake --build build --target
# amtcal_calibration_docs).
find_package(Python3 3.11 QUIET COMPONENTS Interpreter)
add_test(NAME calibration_docs_current
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cmake/generators/amtcal_schemagen.py
          --schema ${PROJECT_SOURCE_DIR}/tcu/calibration/schema.toml
          --check-docs ${PROJECT_SOURCE_DIR}/docs/CALIBRATION_PARAMETERS.md)
set_tests_properties(calibration_docs_current PROPERTIES LABELS tcu)

# Adding a calibration value is one edit to the schema: the generator run on a copy of the schema with
# a new value puts it into its struct, default, host-test view, docs row and calibration-file rows.
add_test(NAME calibration_schema_one_edit
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_schemagen_one_edit.py
          ${PROJECT_SOURCE_DIR}/cmake/generators/amtcal_schemagen.py ${PROJECT_SOURCE_DIR}/tcu/calibration/schema.toml)
set_tests_properties(calibration_schema_one_edit PROPERTIES LABELS tcu)
