amtcal_add_gtest(test_tcu LABEL tcu
  SOURCES test_lookup_table.cpp test_input_conditioning.cpp test_tcu_step.cpp
  LIBS amtcal::tcu)

# Shift management (issue 5): CAN basic functions, shift strategy, diagnostics, gear-shift state machine.
amtcal_add_gtest(test_tcu_shift_management LABEL tcu
  SOURCES test_crc8_e2e.cpp test_can_signal_codec.cpp test_can_dbc_tables.cpp test_can_rx_tx.cpp
          test_shift_strategy.cpp test_dem.cpp test_diagnostic_monitors.cpp
          test_fault_reaction.cpp test_shift_management.cpp
          test_gear_shift_state_machine.cpp
  LIBS amtcal::tcu)
target_compile_definitions(test_tcu_shift_management PRIVATE AMTCAL_DBC_FILE="${PROJECT_SOURCE_DIR}/tcu/can/amtcal_tcu.dbc")
amtcal_add_gtest(test_tcu_shift_management_no_heap LABEL tcu
  SOURCES test_shift_management_no_heap.cpp LIBS amtcal::tcu)
