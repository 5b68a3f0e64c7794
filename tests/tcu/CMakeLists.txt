amtcal_add_gtest(test_tcu LABEL tcu
  SOURCES test_lookup_table.cpp test_input_conditioning.cpp test_tcu_step.cpp test_trajectory_map.cpp
  LIBS amtcal::tcu)

# Actuator control (issue 4): trajectory, super-twisting, differentiator, fuzzy tuner, PI,
# current loop, ASMC, clutch controller, calibration table; test plants in actuator_test_plant.hpp.
amtcal_add_gtest(test_tcu_actuator LABEL tcu
  SOURCES test_super_twisting.cpp test_robust_differentiator.cpp test_fuzzy_tuner.cpp test_pi_controller.cpp
          test_current_controller.cpp test_position_trajectory.cpp test_asmc_tracking.cpp
          test_clutch_controller.cpp test_actuator_calibration.cpp
  LIBS amtcal::tcu)
# Zero heap allocations across 10,000 complete actuator-control steps (own binary: it replaces
# the global allocator, as tests/rules/test_no_heap_in_step.cpp does for tcu_step).
amtcal_add_gtest(test_tcu_actuator_no_heap LABEL tcu SOURCES test_actuator_no_heap.cpp LIBS amtcal::tcu amtcal_test_allocation_counter)
