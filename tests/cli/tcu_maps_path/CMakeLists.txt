# A configure-only probe of amtcal_tcu_tables (cmake/AmtcalTcuTables.cmake) for the ctest
# tcu_maps_relative_to_source_root: the maps of AMTCAL_TCU_MAPS through the same function as the
# tcu library, attached to a custom target so that building it runs only the map generator (no
# compiler is needed). Inputs: AMTCAL_SOURCE_DIR, AMTCAL_TCU_MAPS, PYTHON (the main build's
# interpreter, given so that the probe configures without searching for one).
cmake_minimum_required(VERSION 3.25)
project(amtcal_tcu_maps_path LANGUAGES NONE)
list(APPEND CMAKE_MODULE_PATH ${AMTCAL_SOURCE_DIR}/cmake)
include(AmtcalTcuTables)
add_executable(Python3::Interpreter IMPORTED)
set_target_properties(Python3::Interpreter PROPERTIES IMPORTED_LOCATION ${PYTHON})
add_custom_target(probe ALL)
amtcal_tcu_tables(probe MAPS ${AMTCAL_TCU_MAPS})
