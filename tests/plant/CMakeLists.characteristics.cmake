# Tests of the static characteristics and the sensor model.
# Included from tests/plant/CMakeLists.txt.
amtcal_add_gtest(test_plant_characteristics LABEL plant
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_clutch_characteristics.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_engine_map.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_road_load.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_torsion_damper.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_seat_filter.cpp
          ${CMAKE_CURRENT_LIST_DIR}/test_sensors.cpp
  LIBS amtcal::plant)
