# Sources of the static characteristics and the sensor model.
# plant/CMakeLists.txt includes this file and adds the list to the amtcal_plant library.
set(AMTCAL_PLANT_CHARACTERISTICS_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/src/clutch_characteristics.cpp
    ${CMAKE_CURRENT_LIST_DIR}/src/engine_map.cpp
    ${CMAKE_CURRENT_LIST_DIR}/src/road_load.cpp
    ${CMAKE_CURRENT_LIST_DIR}/src/torsion_damper.cpp
    ${CMAKE_CURRENT_LIST_DIR}/src/seat_filter.cpp
    ${CMAKE_CURRENT_LIST_DIR}/src/sensors.cpp)
