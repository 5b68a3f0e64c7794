# The virtual vehicle: hydro-mechanical AMT, engine, driveline, vehicle (thesis chapter 2).
# Depends on Eigen and SUNDIALS only.
include(${CMAKE_CURRENT_SOURCE_DIR}/sources_characteristics.cmake)
add_library(amtcal_plant STATIC
  ${AMTCAL_PLANT_CHARACTERISTICS_SOURCES}
  src/arkode_dirk_backend.cpp
  src/block_lu_linear_solver.cpp
  src/block_triangular_lu.cpp
  src/coloured_jacobian.cpp
  src/cvode_bdf_backend.cpp
  src/eigen_kernels.cpp
  src/sundials_callbacks.cpp
  src/sundials_integrator.cpp
  src/end_stop.cpp
  src/hydraulic_supply.cpp
  src/pressure_control_valve.cpp
  src/gate_selection.cpp
  src/shift_actuator.cpp
  src/synchronizer.cpp
  src/gearbox.cpp
  src/sleeve_stages.cpp
  src/clutch_actuator.cpp
  src/driveline.cpp
  src/plant_model.cpp
  src/plant.cpp)
add_library(amtcal::plant ALIAS amtcal_plant)
target_include_directories(amtcal_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(amtcal_plant PUBLIC Eigen3::Eigen SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial
                      SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
amtcal_host_flags(amtcal_plant)
