amtcal_add_gtest(test_plant LABEL plant
  SOURCES test_plant_io.cpp
          test_block_triangular_lu.cpp
          test_crankshaft.cpp
          test_plant_jacobian_structure.cpp
          test_sundials_integrator.cpp
          test_hydraulic_supply.cpp
          test_pressure_control_valve.cpp
          test_synchronizer.cpp
          test_plant_shift.cpp
          test_plant_physics.cpp
          test_plant_robustness.cpp
          test_plant_clutch_and_gates.cpp
  LIBS amtcal::plant)
include(${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.characteristics.cmake)
