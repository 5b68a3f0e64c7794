amtcal_add_gtest(test_tcu LABEL tcu
  SOURCES test_lookup_table.cpp test_input_conditioning.cpp test_tcu_step.cpp test_trajectory_map.cpp
  LIBS amtcal::tcu)
