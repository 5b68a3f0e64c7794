# The virtual vehicle: hydro-mechanical AMT, engine, driveline, vehicle (thesis chapter 2).
# Depends on Eigen and SUNDIALS only.
add_library(amtcal_plant INTERFACE)
add_library(amtcal::plant ALIAS amtcal_plant)
target_include_directories(amtcal_plant INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(amtcal_plant INTERFACE Eigen3::Eigen SUNDIALS::cvode SUNDIALS::nvecserial
                      SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
