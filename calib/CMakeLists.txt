# Calibration: SiL coupling, shift-quality evaluation, optimizers, campaigns.
# Depends on tcu + plant + NLopt; the executable adds the CLI/config/format libraries.
add_library(amtcal_calib STATIC
  src/sil_coupling.cpp
)
add_library(amtcal::calib ALIAS amtcal_calib)
target_include_directories(amtcal_calib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(amtcal_calib PUBLIC amtcal::tcu amtcal::plant NLopt::nlopt_cxx)
amtcal_host_flags(amtcal_calib)

add_executable(amtcal-calib app/amtcal_calib_main.cpp)
target_link_libraries(amtcal-calib PRIVATE amtcal::calib CLI11::CLI11 fmt::fmt)
target_compile_definitions(amtcal-calib PRIVATE AMTCAL_VERSION="${PROJECT_VERSION}")
amtcal_host_flags(amtcal-calib)
