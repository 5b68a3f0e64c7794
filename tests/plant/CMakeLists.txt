amtcal_add_gtest(test_plant LABEL plant
  SOURCES test_plant_io.cpp
  LIBS amtcal::plant)
include(${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.characteristics.cmake)
